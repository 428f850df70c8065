// A solution with M_d's free family constant set to a value (see solution.hpp).
//
// The kinetic-energy stage keeps a one-constant family of M_d symbolic, so that the
// potential-energy PDE is solved once for all admissible constants; the control stage then
// evaluates each candidate on an instance made here, without solving any PDE again. Every
// expression of the family is substituted, and the instance is checked again by substitution,
// since a particular value can degenerate (an invariant that vanishes or stops being
// independent, a denominator that vanishes).
#include <fmt/format.h>

#include <string>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/integrals/first_integrals.hpp"
#include "solve_one.hpp"

namespace idapbc::solution {

namespace {

using GiNaC::ex;

// Σ_i P_i ∂f/∂x_i of one PDE.
ex apply_pde(const matching::Pde& pde, const ex& f) {
  ex r = 0;
  for (std::size_t i = 0; i < pde.variables.size(); ++i) r += pde.coefficients[i] * f.diff(pde.variables[i]);
  return r;
}

// `text` with the printed form of `from` replaced by that of `to` (the "use" of a Pfaffian
// combination names the invariant it gave).
std::string reprinted(std::string text, const ex& from, const ex& to) {
  const std::string a = expr::print(from), b = expr::print(to);
  if (auto at = text.find(a); at != std::string::npos) text.replace(at, a.size(), b);
  return text;
}

// The instance of the potential-energy solution, checked; false when it degenerates.
bool instantiate_solved(Solved& s, const std::vector<matching::Pde>& pdes, const GiNaC::exmap& m) {
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(m, GiNaC::subs_options::no_pattern)); };
  std::vector<ex> values;
  for (auto& inv : s.invariants) {
    inv.value = tidy(sub(inv.value), s.variables);
    for (auto& l : inv.multipliers) l = sub(l);
    if (!expr::depends_on(inv.value, s.variables)) return false;  // became a constant
    values.push_back(inv.value);
  }
  if (s.particular) s.particular = sub(*s.particular);
  if (s.multiplier) s.multiplier = sub(*s.multiplier);
  if (s.obstruction) s.obstruction = sub(*s.obstruction);
  if (integrals::jacobian_rank(values, s.variables) < values.size()) return false;
  for (const auto& pde : pdes) {
    for (const ex& v : values)
      if (!expr::vanishes(apply_pde(pde, v))) return false;
    if (s.particular && !s.implicit && !s.multiplier && !expr::vanishes(apply_pde(pde, *s.particular) - pde.rhs))
      return false;
  }
  return true;
}

}  // namespace

std::optional<Solution> instantiate(const Solution& s, const GiNaC::numeric& value) {
  if (!s.kinetic || !s.kinetic->constant) return s;
  const GiNaC::symbol C = *s.kinetic->constant;
  const GiNaC::exmap m{{C, value}};
  auto sub = [&](const ex& e) { return GiNaC::normal(e.subs(m, GiNaC::subs_options::no_pattern)); };
  std::optional<Solution> out;
  // A pole at this value (GiNaC's pole_error) is a degenerate instance, not an error.
  expr::cas_attempt([&] {
    Solution r = s;
    Kinetic& k = *r.kinetic;
    k.constant.reset();
    k.candidates = {value};
    if (k.solution) k.solution = sub(*k.solution);
    if (k.M_d) k.M_d = subs_matrix(*k.M_d, m);
    if (k.J_2) k.J_2 = subs_matrix(*k.J_2, m);
    if (k.H_d) k.H_d = sub(*k.H_d);
    model::Model& model = r.pfaffian.matching.model;
    model.M_d = subs_matrix(model.M_d, m);
    model.Md_Minv = subs_matrix(model.Md_Minv, m);
    if (k.M_d) {
      if (expr::vanishes(k.M_d->determinant())) return;
      k.M_d_positive = md_positive(*k.M_d, model);
    }
    for (auto& pde : r.pfaffian.matching.pdes) {
      for (auto& c : pde.coefficients) c = sub(c);
      pde.rhs = sub(pde.rhs);
    }
    for (auto& sys : r.pfaffian.systems) {
      for (auto& d : sys.denominators) d = sub(d);
      for (auto& comb : sys.combinations) {
        for (auto& l : comb.multipliers) l = sub(l);
        comb.curl_test = sub(comb.curl_test);
      }
    }
    // The combinations name the invariants they gave: reprinted with the instance.
    for (std::size_t i = 0; i < r.solutions.size(); ++i) {
      const Solved& before = s.solutions[i];
      Solved& after = r.solutions[i];
      if (!instantiate_solved(after, r.pfaffian.matching.pdes, m)) return;
      if (i == 0 && !r.pfaffian.systems.empty())
        for (std::size_t j = 0; j < after.invariants.size() && j < r.pfaffian.systems[0].combinations.size(); ++j)
          r.pfaffian.systems[0].combinations[j].use = reprinted(r.pfaffian.systems[0].combinations[j].use,
                                                                 before.invariants[j].value, after.invariants[j].value);
    }
    out = std::move(r);
  });
  return out;
}

}  // namespace idapbc::solution
