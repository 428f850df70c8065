// Mechanical specs: kinetic-energy matching for the unknowns of M_d, then
// the potential-energy PDE with the solved M_d (see solve_one.hpp).
//
// The kinetic-energy conditions of one unknown function f(args) are
// written as a quasi-linear PDE in (args, f); its first integrals phi give
// the implicit solution Phi(phi) = 0, and an invariant linear in f gives
// the explicit family f = (C - B)/A. C is chosen from a short list so that
// M_d is positive definite at the equilibrium; the choice is reported.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <utility>

#include "idapbc/expr/gave_up.hpp"

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/matching/kinetic.hpp"
#include "idapbc/model/model.hpp"
#include "ke_system.hpp"
#include "solve_one.hpp"

namespace idapbc::solution {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

void collect_calls(const ex& e, GiNaC::exset& calls) {
  for (const auto& c : expr::unknown_function_calls(e))
    if (!GiNaC::is_a<GiNaC::fderivative>(c)) calls.insert(c);
}

}  // namespace

GiNaC::matrix subs_matrix(const GiNaC::matrix& M, const GiNaC::exmap& s) {
  GiNaC::matrix r(M.rows(), M.cols());
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) r(i, j) = GiNaC::normal(M(i, j).subs(s));
  return r;
}

std::optional<bool> md_positive(const GiNaC::matrix& M, const model::Model& m) {
  if (m.equilibrium.empty()) return std::nullopt;
  GiNaC::exmap point = m.parameter_values;
  for (const auto& [s, v] : m.equilibrium) point[s] = v.subs(m.parameter_values);
  std::vector<std::vector<double>> a(M.rows(), std::vector<double>(M.cols()));
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) {
      auto v = expr::evaluate(M(i, j), point);
      if (!v || !std::isfinite(*v)) return std::nullopt;
      a[i][j] = *v;
    }
  return model::min_eigenvalue(a) > 1e-12;
}

namespace {

// The constants tried for a one-constant family of M_d, in this order.
constexpr int kFamilyConstants[] = {0, 1, -1, 2, -2, 10, -10};

std::string first_choice(const std::string& C, const GiNaC::numeric& value, bool with_equilibrium) {
  return fmt::format("{} = {}: {}", C, expr::print(value),
                     with_equilibrium ? "the first admissible constant, M_d positive definite at the equilibrium"
                                      : "M_d nonsingular (no equilibrium given: positive definiteness not checked)");
}

bool used(const GiNaC::matrix& M, const symbol& p) {
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j)
      if (M(i, j).has(p)) return true;
  return false;
}

// The family's constant: the spec's parameter `C` when it declares one that no expression uses
// (so the user can fix it, `parameters: {C: 1}`, or tune it, `design.tune: {C: [lo, hi]}`), else
// a fresh symbol C (C_1, ... when C is taken).
symbol family_constant(const model::Model& m, expr::SymbolTable& table) {
  for (const auto& par : m.spec.parameters) {
    if (par.name != "C") continue;
    const symbol& p = par.symbol;
    bool in_use = m.V.has(p) || used(m.M, p) || used(m.G, p) || used(m.M_d, p) || used(m.Md_Minv, p) || used(m.Kv, p);
    for (const auto& [x, v] : m.equilibrium) in_use = in_use || v.has(p);
    if (!in_use) return p;
  }
  return table.internal_symbol("C");
}

// The values tried for the family constant C, in order: the spec's value of C if it gives one;
// the default ones within its box if it is tuned (its box is then the control stage's to search);
// else the default ones.
std::vector<GiNaC::numeric> family_values(const model::Model& m, const symbol& C) {
  std::vector<GiNaC::numeric> out;
  for (const auto& par : m.spec.parameters)
    if (par.symbol.is_equal(C) && par.value) return {*par.value};
  const spec::Tuned* box = nullptr;
  for (const auto& t : m.spec.tune)
    if (t.symbol.is_equal(C)) box = &t;
  for (int v : kFamilyConstants)
    if (!box || (box->lo <= v && v <= box->hi)) out.push_back(v);
  if (out.empty()) out.push_back((box->lo + box->hi) / 2);
  return out;
}


// M_d's unknown functions in the spec's order; false if an argument is not a coordinate.
bool ke_unknowns(const model::Model& m, const GiNaC::exset& calls, std::vector<ke::Unknown>& out) {
  for (const auto& uf : m.spec.unknowns)
    for (const auto& call : calls) {
      if (GiNaC::ex_to<GiNaC::function>(call).get_name() != uf.name) continue;
      ke::Unknown u{call, uf.name, {}};
      for (std::size_t i = 0; i < call.nops(); ++i) {
        if (!GiNaC::is_a<symbol>(call.op(i))) return false;
        u.args.push_back(GiNaC::ex_to<symbol>(call.op(i)));
      }
      out.push_back(std::move(u));
    }
  return out.size() == calls.size();
}

// Several unknowns, or one with an algebraic condition or none: the general solver
// (ke_system.hpp). Its constants become parameters of the design, the design search's to
// choose (tuned in [-10, 10]) unless the spec fixes them.
void system_stage(KineticStage& out, const std::vector<ke::Unknown>& unknowns, const Deadline& deadline) {
  Kinetic& kin = out.kinetic;
  model::Model& m0 = out.pfaffian.matching.model;
  ke::System sys = ke::solve_system(kin.conditions, unknowns, m0, m0.spec.symbols, deadline);
  std::vector<std::string> names;
  for (const auto& u : unknowns) names.push_back(u.name);
  kin.function = fmt::format("{}", fmt::join(names, ", "));
  kin.steps = sys.steps;
  kin.free = sys.free;
  if (!sys.pdes.empty()) kin.pde = sys.pdes.front();
  if (!sys.solved) {
    kin.status = Status::unsolved;
    kin.reason = sys.reason;
    return;
  }
  kin.status = Status::solved;
  kin.functions = sys.values;
  out.solved = sys.substitution;
  std::vector<std::string> tuned;
  for (const auto& c : sys.constants) {
    kin.constants.push_back({c.symbol, c.role});
    spec::Parameter* declared = nullptr;
    for (auto& par : m0.spec.parameters)
      if (par.symbol.is_equal(c.symbol)) declared = &par;
    if (declared && declared->value) continue;  // the spec fixes it
    if (!declared) {
      m0.spec.parameters.push_back(spec::Parameter{c.symbol.get_name(), c.symbol, c.written, {}});
      declared = &m0.spec.parameters.back();
    }
    declared->value = c.written;
    m0.parameter_values[c.symbol] = c.written;
    // The box: ten times the first admissible value either side ([-10, 10] for 0).
    const GiNaC::numeric w = c.written.is_zero() ? GiNaC::numeric(10) : 10 * GiNaC::abs(c.written);
    if (!c.box) m0.spec.tune.push_back(spec::Tuned{c.symbol, -w, w, {}});
    tuned.push_back(c.symbol.get_name());
  }
  if (!tuned.empty())
    kin.choice = fmt::format("{} chosen by the design search (each within ten times its first admissible value, unless the spec "
                             "names it); "
                             "first admissible values {}",
                             fmt::join(tuned, ", "), [&] {
                               std::vector<std::string> v;
                               for (const auto& c : sys.constants)
                                 v.push_back(c.symbol.get_name() + " = " + expr::print(c.written));
                               return fmt::format("{}", fmt::join(v, ", "));
                             }());
}

// The kinetic-energy stage's work (see solve_kinetic): the conditions, and M_d's unknown
// solved from them; the result goes into `out`, kept as far as it got when the time limit
// interrupts it.
void kinetic_stage(KineticStage& out, const Deadline& deadline) {
  const model::Model& m0 = out.pfaffian.matching.model;
  Kinetic& kin = out.kinetic;
  matching::Kinetic& km = out.matching;
  // Only the factors that can vanish on an admissible M_d (see essential_part).
  const ex det_Md = GiNaC::normal(m0.M_d.determinant()).numer();
  for (auto& c : km.conditions) c = ke::essential_part(c, det_Md);
  kin.conditions = km.conditions;

  GiNaC::exset calls;
  std::vector<ke::Unknown> unknowns;
  for (unsigned i = 0; i < m0.M_d.rows(); ++i)
    for (unsigned j = 0; j < m0.M_d.cols(); ++j) collect_calls(m0.M_d(i, j), calls);
  GiNaC::exmap& solved = out.solved;  // f(args) -> expression, D[k](f)(args) -> derivative

  if (calls.empty()) {
    if (!kin.conditions.empty()) {
      kin.status = Status::incompatible;
      kin.reason = "M_d does not satisfy the kinetic-energy matching for any J_2 linear in p";
      return;
    }
    kin.status = Status::solved;
  } else if (!ke_unknowns(m0, calls, unknowns)) {
    kin.status = Status::unsolved;
    kin.reason = "the unknown function's arguments must be coordinates";
  } else if (calls.size() > 1) {
    system_stage(out, unknowns, deadline);
  } else {
    const ke::Unknown& f = unknowns.front();
    const ex call = f.call;
    const std::string fname = f.name;
    kin.function = fname;
    auto unsolved = [&](std::string reason) {
      kin.status = Status::unsolved;
      kin.reason = std::move(reason);
    };
    symbol u(fname);
    const ke::Pdes built = ke::one_unknown_pdes(kin.conditions, f, u, m0.coordinates);
    // An algebraic condition, or none: the general solver (case splits, a free function).
    if (kin.conditions.empty() || built.reason == "a kinetic-energy condition is algebraic in " + fname) {
      system_stage(out, unknowns, deadline);
    } else if (!built.reason.empty()) {
      unsolved(built.reason);
    } else {
      const std::vector<matching::Pde>& pdes = built.pdes;
      std::vector<const matching::Pde*> ptrs;
      for (const auto& p : pdes) ptrs.push_back(&p);
      std::vector<pfaffian::System> none;
      Solved ks = solve_one(ptrs, deadline, none, out.pfaffian.matching.model.parameter_values);
      kin.pde = ks;
      if (ks.timed_out) throw Timeout();  // the conditions and what was found are kept
      // An invariant A u^k + B gives u = ((C - B)/A)^(1/k), checked below by substitution,
      // whether or not all invariants were found.
      const std::optional<ke::FamilyForm> family = ke::family_form(ks, u);
      if (!family) {
        unsolved("no first integral of the kinetic-energy PDE is of the form A " + fname + "^k + B");
      } else {
        // (the table is this stage's own copy of the spec's)
        const symbol C = family_constant(m0, out.pfaffian.matching.model.spec.symbols);
        auto substitution = [&](const ex& value) { return ke::substitution(f, value); };
        auto conditions_hold = [&](const GiNaC::exmap& sub) {
          for (const auto& c : kin.conditions)
            if (!expr::vanishes(c.subs(sub, GiNaC::subs_options::no_pattern))) return false;
          return true;
        };
        // An even power: the branch + first, then -.
        ex fam;
        for (int sign : family->power % 2 == 0 ? std::vector<int>{1, -1} : std::vector<int>{1}) {
          fam = ke::family_value(*family, C, sign);
          // The admissible constants, in a fixed order: the KE conditions hold (checked by
          // substitution), M_d is nonsingular and, where x* is given, positive definite there.
          for (const GiNaC::numeric& cv : family_values(m0, C)) {
            ex uc = GiNaC::normal(fam.subs(C == cv));
            if (uc.is_zero()) continue;
            GiNaC::exmap sub = substitution(uc);
            if (!conditions_hold(sub)) continue;
            GiNaC::matrix Md = subs_matrix(m0.M_d, sub);
            if (expr::vanishes(Md.determinant())) continue;
            auto pd = md_positive(Md, m0);
            if (pd && !*pd) continue;
            kin.candidates.push_back(cv);
          }
          if (!kin.candidates.empty()) break;
        }
        kin.family = fname + " = " + expr::print(fam) + " (" + C.get_name() + " constant)";
        if (kin.candidates.empty()) {
          unsolved(fmt::format("no value of {} in {} gives a nonsingular, positive definite M_d", C.get_name(),
                               expr::print_numbers(family_values(m0, C))));
        } else {
          kin.status = Status::solved;
          out.first_value = GiNaC::normal(fam.subs(C == kin.candidates.front()));
          out.first_constant = substitution(out.first_value);
          // The family itself, C kept symbolic: the potential-energy PDE is solved once for every
          // admissible constant, and the control stage chooses among them (solution::instantiate).
          GiNaC::exmap sym = substitution(fam);
          if (conditions_hold(sym)) {
            solved = sym;
            kin.solution = fam;
            kin.constant = C;
            kin.choice = fmt::format("{} free: the admissible constants are {} (M_d nonsingular{}); the "
                                     "control stage chooses one",
                                     C.get_name(), expr::print_numbers(kin.candidates),
                                     m0.equilibrium.empty() ? "" : " and positive definite at x*");
          } else {
            solved = *out.first_constant;
            kin.solution = out.first_value;
            kin.choice = first_choice(C.get_name(), kin.candidates.front(), !m0.equilibrium.empty());
          }
        }
      }
    }
  }
}

// The potential-energy stage's work (see solve_potential): M_d and J_2 from the kinetic stage,
// and the potential-energy PDE with that M_d.
void potential_stage(Solution& out, const KineticStage& k, const Deadline& deadline) {
  const model::Model& m0 = k.pfaffian.matching.model;
  Kinetic& kin = *out.kinetic;
  auto potential = [&](const GiNaC::exmap& solved_map) {
    model::Model m1 = m0;
    m1.M_d = subs_matrix(m0.M_d, solved_map);
    m1.Md_Minv = subs_matrix(m0.Md_Minv, solved_map);
    kin.M_d = m1.M_d;
    kin.M_d_positive = md_positive(m1.M_d, m1);
    std::vector<symbol> free_alphas;
    kin.J_2 = matching::solve_J2(k.matching, solved_map, &free_alphas);
    kin.J2_free.clear();
    for (const auto& a : free_alphas) kin.J2_free.push_back(a.get_name());
    kin.verified = kin.J_2 && matching::kinetic_holds(k.matching, solved_map, *kin.J_2);
    out.pfaffian = pfaffian::derive_pfaffian(matching::derive_matching(m1));
    std::vector<const matching::Pde*> ptrs;
    for (const auto& e : out.pfaffian.matching.pdes) ptrs.push_back(&e);
    out.solutions.clear();
    if (!ptrs.empty())
      out.solutions.push_back(solve_one(ptrs, deadline, out.pfaffian.systems, m1.parameter_values));
  };
  potential(k.solved);
  // With C symbolic, the matching or the potential-energy PDE may not go through where a
  // number would: then the first admissible constant, as a number.
  const bool family_solved = kin.verified && !out.solutions.empty() && out.solutions.back().status == Status::solved;
  if (kin.constant && !family_solved && k.first_constant) {
    kin.choice = first_choice(kin.constant->get_name(), kin.candidates.front(), !m0.equilibrium.empty());
    kin.constant.reset();
    kin.candidates.resize(1);
    kin.solution = k.first_value;
    potential(*k.first_constant);
  }
  if (!kin.verified) {
    kin.status = Status::unsolved;
    kin.reason = "the kinetic-energy matching did not verify with the solved M_d and J_2";
  }
}

}  // namespace

KineticStage solve_kinetic(const pfaffian::Pfaffian& p, const Deadline& deadline) {
  const auto t0 = std::chrono::steady_clock::now();
  KineticStage out{p, matching::kinetic_matching(p.matching.model), {}, {}, std::nullopt, 0, 0};
  try {
    expr::cas_attempt([&] { kinetic_stage(out, deadline); },
                      [&](const std::exception& e) {
                        out.kinetic.status = Status::unsolved;
                        out.kinetic.reason = gave_up_reason(e);
                      });
  } catch (const Timeout&) {
    out.kinetic.status = Status::unsolved;
    out.kinetic.reason = "time limit reached";
    out.kinetic.timed_out = true;
  }
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Solution solve_potential(const KineticStage& k, const Deadline& deadline) {
  const auto t0 = std::chrono::steady_clock::now();
  Solution out{k.pfaffian, {}, k.kinetic, 0};
  auto failed = [&](Status status, const std::string& reason, bool timed_out) {
    out.solutions.clear();
    Solved s;
    s.status = status;
    s.reason = reason;
    s.timed_out = timed_out;
    s.unknown = out.pfaffian.matching.unknown;
    s.variables = k.pfaffian.matching.model.coordinates;
    if (status == Status::incompatible && !k.kinetic.conditions.empty()) s.obstruction = k.kinetic.conditions[0];
    out.solutions.push_back(s);
  };
  if (k.kinetic.status == Status::incompatible) {
    failed(Status::incompatible, k.kinetic.reason, false);
  } else if (k.kinetic.status != Status::solved) {
    failed(Status::unsolved, k.kinetic.timed_out ? k.kinetic.reason : "kinetic-energy matching: " + k.kinetic.reason,
           k.kinetic.timed_out);
  } else {
    try {
      expr::cas_attempt([&] { potential_stage(out, k, deadline); },
                        [&](const std::exception& e) { failed(Status::unsolved, gave_up_reason(e), false); });
    } catch (const Timeout&) {
      failed(Status::unsolved, "time limit reached", true);
    }
  }
  out.milliseconds =
      k.milliseconds + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace idapbc::solution
