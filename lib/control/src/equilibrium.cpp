// Equilibrium assignment: Phi such that x* is a strict minimum of H_d.
#include "equilibrium.hpp"

#include "definite.hpp"
#include "dense.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "idapbc/core/errors.hpp"
#include <stdexcept>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/expr/parse.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/model/model.hpp"

namespace idapbc::control::detail {

namespace {

using GiNaC::ex;

// e at the point; a division by zero there (GiNaC throws a pole_error) is reported as the
// expression being singular at the equilibrium.
ex at(const ex& e, const GiNaC::exmap& point) {
  try {
    return GiNaC::normal(e.subs(point, GiNaC::subs_options::no_pattern));
  } catch (const GiNaC::pole_error&) {
    throw std::domain_error(expr::print(e) + " is singular at the equilibrium");
  }
}

// e at the point when only its numeric value is wanted: without a normal form (that of a long
// Hessian entry, such as one with the angle of a rotation, costs seconds), the normal form only
// where the plain substitution meets 0/0.
ex at_for_numbers(const ex& e, const GiNaC::exmap& point) {
  try {
    return e.subs(point, GiNaC::subs_options::no_pattern);
  } catch (const GiNaC::pole_error&) {
    return at(e, point);
  }
}

// The Hessian at the point of the function whose gradient is `grad` (in x): entry (i, j) the
// derivative in x_j of grad_i with the other coordinates at the point already (far smaller than
// grad_i, whose derivative is not needed elsewhere), then x_j at the point; where that meets a
// pole, the derivative of grad_i itself at the point (at_for_numbers).
std::vector<std::vector<ex>> hessian_at(const std::vector<ex>& grad, const std::vector<GiNaC::symbol>& x,
                                        const GiNaC::exmap& point, const Deadline& deadline) {
  std::vector<std::vector<ex>> H(x.size(), std::vector<ex>(x.size()));
  for (std::size_t j = 0; j < x.size(); ++j) {
    GiNaC::exmap others = point;
    others.erase(x[j]);
    const auto own = point.find(x[j]);
    const GiNaC::exmap at_j{{x[j], own == point.end() ? ex(x[j]) : own->second}};
    for (std::size_t i = 0; i <= j; ++i) {
      deadline.check();
      ex h;
      try {
        h = grad[i].subs(others, GiNaC::subs_options::no_pattern).diff(x[j]).subs(at_j, GiNaC::subs_options::no_pattern);
      } catch (const GiNaC::pole_error&) {
        h = at_for_numbers(grad[i].diff(x[j]), point);
      }
      H[i][j] = H[j][i] = h;
    }
  }
  return H;
}

// e (a constant once the parameters have their values) is zero to 30 digits, evaluated in 50.
bool zero_at_values(const ex& e, const GiNaC::exmap& values) {
  Precision digits(50);
  ex v = e.subs(values, GiNaC::subs_options::no_pattern).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) return false;
  return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(v)) < GiNaC::numeric(1, 10).power(30);
}

GiNaC::exmap merged(const GiNaC::exmap& a, const GiNaC::exmap& b) {
  GiNaC::exmap m = a;
  m.insert(b.begin(), b.end());
  return m;
}

bool positive(const std::vector<double>& eig, double scale) {
  return !eig.empty() && eig.front() > 1e-9 * scale;
}

std::string names_of(const std::vector<GiNaC::symbol>& xi) {
  std::string s;
  for (std::size_t k = 0; k < xi.size(); ++k)
    s += (k == 0 ? "" : k + 1 == xi.size() ? " and " : ", ") + xi[k].get_name();
  return s.empty() ? "constants" : s;
}

// The names of Phi's arguments: xi1, xi2, ... unless one of them is a name of the spec's
// (a parameter called xi1), then xi_1, xi_2, ... (and so on): never the same name as a spec
// symbol. Made by (a copy of) the spec's table; parse_phi declares them in the user's Phi.
std::vector<GiNaC::symbol> xi_symbols(std::size_t k, const spec::Spec& spec) {
  auto taken = [&](const std::string& prefix) {
    for (std::size_t i = 1; i <= k; ++i) {
      const std::string name = prefix + std::to_string(i);
      if (spec.symbols.find(name) || expr::is_builtin(name)) return true;
    }
    return false;
  };
  std::string prefix = "xi";
  while (taken(prefix)) prefix += "_";
  expr::SymbolTable table = spec.symbols;
  std::vector<GiNaC::symbol> xi;
  for (std::size_t i = 1; i <= k; ++i) xi.push_back(table.internal_symbol(prefix + std::to_string(i)));
  return xi;
}

// The user's Phi, parsed with xi1..xik declared. Throws UserError.
ex parse_phi(const spec::Text& text, const spec::Spec& spec, std::vector<GiNaC::symbol>& xi) {
  expr::SymbolTable table = spec.symbols;
  for (auto& s : xi) s = table.declare_symbol(s.get_name(), expr::NameKind::variable, text.where);
  ex phi = expr::parse(text.text, table, text.where);
  std::vector<std::string> bad;
  for (const auto& [name, entry] : table.entries()) {
    if (entry.kind == expr::NameKind::parameter || entry.kind == expr::NameKind::variable) continue;
    if (!GiNaC::is_a<GiNaC::symbol>(entry.value)) continue;
    if (phi.has(entry.value)) bad.push_back("'" + name + "'");
  }
  if (!expr::unknown_function_calls(phi).empty()) bad.push_back("an unknown function");
  if (!bad.empty()) {
    std::string list;
    for (std::size_t i = 0; i < bad.size(); ++i) list += (i ? ", " : "") + bad[i];
    throw errors::phi_arguments(text.where, list, names_of(xi));
  }
  return phi;
}

}  // namespace

GiNaC::ex phi_of_x(const Equilibrium& e, const std::vector<GiNaC::ex>& invariants) {
  GiNaC::exmap m;
  for (std::size_t k = 0; k < e.xi.size(); ++k) m[e.xi[k]] = invariants[k];
  return e.Phi ? e.Phi->subs(m, GiNaC::subs_options::no_pattern) : ex(0);
}

Equilibrium choose_phi(const Shaping& s, const spec::Spec& spec, const Deadline& deadline) {
  Equilibrium eq;
  const std::size_t n = s.coordinates.size(), k = s.invariants.size();
  eq.xi = xi_symbols(k, spec);
  if (spec.Phi) {
    eq.Phi = parse_phi(*spec.Phi, spec, eq.xi);  // xi now the table's symbols
    eq.user_Phi = true;
  }
  eq.given = !s.point.empty();
  if (!eq.given) {
    eq.reason = "no equilibrium given (design.equilibrium)";
    return eq;
  }
  for (const ex& inv : s.invariants) eq.xi_star.push_back(at(inv, s.point));
  if (eq.user_Phi) {
    eq.assignable = true;  // decided by check_minimum
    return eq;
  }

  // grad H_d(x*) = g0 + Jx' a = 0: a from the normal equations (Jx Jx') a = -Jx g0,
  // consistent for any x*; whether the residual vanishes is checked next.
  std::vector<ex> g0(n);
  std::vector<std::vector<ex>> Jx(k, std::vector<ex>(n));
  for (std::size_t i = 0; i < n; ++i) {
    deadline.check();
    g0[i] = at(s.E.diff(s.coordinates[i]), s.point);
    for (std::size_t j = 0; j < k; ++j) Jx[j][i] = at(s.invariants[j].diff(s.coordinates[i]), s.point);
  }
  std::vector<GiNaC::symbol> a(k);
  GiNaC::lst eqs, unknowns;
  expr::SymbolTable scratch = spec.symbols;  // the unknown gradient of Phi at xi*
  for (std::size_t j = 0; j < k; ++j) {
    a[j] = scratch.internal_symbol(fmt::format("a{}", j + 1));
    unknowns.append(a[j]);
  }
  for (std::size_t l = 0; l < k; ++l) {
    ex lhs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ex gi = g0[i];
      for (std::size_t j = 0; j < k; ++j) gi += Jx[j][i] * a[j];
      lhs += Jx[l][i] * gi;
    }
    eqs.append(lhs == 0);
  }
  GiNaC::exmap asol;
  if (k > 0) {
    const ex sol = expr::cas_attempt([&] { return GiNaC::lsolve(eqs, unknowns); }).value_or(GiNaC::lst{});
    for (std::size_t j = 0; j < sol.nops(); ++j) asol[sol.op(j).lhs()] = sol.op(j).rhs();
    for (auto& [sym, val] : asol) val = GiNaC::normal(val.subs(asol));
    for (const auto& sym : a)
      if (!asol.count(sym) || asol[sym].has(sym)) asol[sym] = 0;  // free: any value, take 0
    for (auto& [sym, val] : asol) val = GiNaC::normal(val.subs(asol));
  }
  for (const auto& sym : a) eq.a.push_back(asol[sym]);
  std::vector<ex> residual(n);
  for (std::size_t i = 0; i < n; ++i) {
    residual[i] = g0[i];
    for (std::size_t j = 0; j < k; ++j) residual[i] += Jx[j][i] * eq.a[j];
    residual[i] = GiNaC::normal(residual[i]);
  }
  bool exact = true, approximately = true;
  for (const ex& r : residual) {
    if (expr::zero_evidence(r)) continue;
    exact = false;
    auto v = expr::evaluate(r, s.parameters);
    if (!v || std::abs(*v) > 1e-9) approximately = false;
  }
  if (!exact && !approximately) {
    std::string g;
    for (std::size_t i = 0; i < n; ++i) g += (i ? ", " : "") + expr::print(residual[i]);
    eq.reason = fmt::format(
        "no Phi makes grad H_d vanish at x*: grad H_d(x*) = [{}] for the best choice of Phi's "
        "gradient; x* is not an equilibrium any Phi(xi) can assign",
        g);
    return eq;
  }

  // Hessian of E + a'xi at x*, restricted to the kernel of Jx.
  ex Ea = s.E;
  for (std::size_t j = 0; j < k; ++j) Ea += eq.a[j] * s.invariants[j];
  std::vector<std::vector<ex>> H = hessian(Ea, s.coordinates);
  for (auto& row : H)
    for (ex& h : row) h = at_for_numbers(h, s.point);
  auto B = numeric(H, s.parameters);
  auto J = numeric(Jx, merged(s.point, s.parameters));
  if (!B || !J) {
    const bool all_values = std::all_of(spec.parameters.begin(), spec.parameters.end(),
                                        [](const spec::Parameter& p) { return p.value.has_value(); });
    eq.reason = all_values ? "the Hessian of H_d at x* is not finite at the parameter values (a denominator "
                             "vanishes there)"
                           : "the Hessian at x* has no numeric value (give every parameter a value)";
    return eq;
  }
  auto Z = kernel(*J, n);
  eq.restricted_hessian = restrict_to(*B, Z);
  const Dense& R = eq.restricted_hessian;
  eq.restricted_eigenvalues = model::eigenvalues(R);
  const double scale = scale_of(*B);
  if (!Z.empty() && !positive(eq.restricted_eigenvalues, scale)) {
    const double low = eq.restricted_eigenvalues.front();
    const bool singular = std::abs(low) <= 1e-9 * scale;
    if (singular) eq.restricted_eigenvalues.front() = 0;
    eq.reason = fmt::format(
        "no Phi makes x* a strict minimum: the Hessian of H_d at x* restricted to the kernel of "
        "the invariants' Jacobian (the directions Phi cannot shape) {}",
        singular ? "is singular (eigenvalue 0)" : fmt::format("has the negative eigenvalue {:.6g}", low));
    return eq;
  }
  // kappa = 10^e, |e| <= 12, chosen by the conditioning of B + kappa Jx'Jx (the ratio of its
  // smallest to its largest eigenvalue): of the powers of ten that come within a factor 2 of
  // the best ratio, the one nearest 1 (the smaller on a tie). The invariants' gradients at x*
  // set the scale: a fixed kappa = 1, 10, ... gave nearly singular minima when they are small
  // (1e-4) and needlessly stiff ones when they are large.
  if (spec.kappa) {  // the user's: checked like any other choice (check_minimum)
    eq.kappa = *spec.kappa;
    eq.kappa_given = true;
  }
  std::vector<std::pair<int, double>> ratios;  // e, ratio (positive definite ones only)
  double best_ratio = 0;
  for (int e = -12; e <= 12 && !eq.kappa_given; ++e) {
    const double kappa = std::pow(10.0, e);
    Dense C = *B;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t l = 0; l < k; ++l) C[i][j] += kappa * (*J)[l][i] * (*J)[l][j];
    const auto eig = model::eigenvalues(C);
    if (!positive(eig, scale_of(C))) continue;
    ratios.push_back({e, eig.front() / eig.back()});
    best_ratio = std::max(best_ratio, ratios.back().second);
  }
  std::optional<int> chosen;
  for (const auto& [e, ratio] : ratios)
    if (ratio >= best_ratio / 2 && (!chosen || std::abs(e) < std::abs(*chosen))) chosen = e;
  if (chosen && !eq.kappa_given) eq.kappa = GiNaC::pow(10, *chosen);
  if (!eq.kappa) {
    eq.reason = "no gain 1e-12 <= kappa <= 1e12 makes the Hessian of H_d at x* positive definite";
    return eq;
  }
  ex phi = 0;
  for (std::size_t j = 0; j < k; ++j) {
    ex d = eq.xi[j] - eq.xi_star[j];
    phi += eq.a[j] * d + *eq.kappa * GiNaC::pow(d, 2) / 2;
  }
  eq.Phi = phi;
  eq.assignable = true;
  return eq;
}

void check_minimum(Equilibrium& e, const GiNaC::ex& H_d, const std::vector<GiNaC::symbol>& x,
                   const GiNaC::exmap& point, const GiNaC::exmap& parameters, const Deadline& deadline) {
  bool zero = true;
  e.grad_verified_by = Evidence::symbolic;
  std::vector<ex> grad;  // kept for the Hessian
  for (const auto& xi : x) {
    deadline.check();
    grad.push_back(H_d.diff(xi));
    ex g = at(grad.back(), point);
    if (const auto ev = expr::zero_evidence(g)) {
      if (*ev == Evidence::numeric && e.grad_verified_by == Evidence::symbolic) e.grad_verified_by = Evidence::numeric;
      continue;
    }
    if (zero_at_values(g, parameters)) {
      e.grad_verified_by = Evidence::numeric_at_values;
      continue;
    }
    zero = false;
  }
  e.grad_zero = zero;
  const std::vector<std::vector<ex>> H = hessian_at(grad, x, point, deadline);
  // The verdict is the exact (or margin-checked) one; the eigenvalues are for people.
  const Definiteness d = positive_definite(H, parameters);
  e.hessian_positive = d.verdict == Definite::positive;
  e.hessian_exact = d.exact;
  if (auto B = numeric(H, parameters)) e.eigenvalues = model::eigenvalues(*B);
  if (*e.hessian_positive && !e.eigenvalues.empty() && e.eigenvalues.back() > 0)
    e.ill_conditioned = e.eigenvalues.front() / e.eigenvalues.back() < kIllConditioned;
  e.assignable = e.assignable && zero && *e.hessian_positive;
  if (!zero) {
    if (e.reason.empty()) e.reason = "grad H_d(x*) is not zero with this Phi";
  } else if (!*e.hessian_positive && e.reason.empty()) {
    if (e.eigenvalues.empty())
      e.reason = "the Hessian at x* has no numeric value (give every parameter a value)";
    else if (d.verdict == Definite::not_positive)
      e.reason = fmt::format("the Hessian of H_d at x* is not positive definite (eigenvalue {:.6g}){}",
                             e.eigenvalues.front(),
                             e.kappa_given ? " with design.kappa = " + expr::print(*e.kappa) + "; a larger kappa may make it so" : "");
    else
      e.reason = fmt::format(
          "the Hessian of H_d at x* is singular up to rounding (smallest eigenvalue {:.6g}): "
          "x* is not proved a strict minimum",
          e.eigenvalues.front());
  }
}

}  // namespace idapbc::control::detail
