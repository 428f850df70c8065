// Mechanical specs: kinetic-energy matching for the unknowns of M_d, then
// the potential-energy PDE with the solved M_d (see solve_one.hpp).
//
// The kinetic-energy conditions of one unknown function f(args) are
// written as a quasi-linear PDE in (args, f); its first integrals phi give
// the implicit solution Phi(phi) = 0, and an invariant linear in f gives
// the explicit family f = (C - B)/A. C is chosen from a short list so that
// M_d is positive definite at the equilibrium; the choice is reported.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <utility>

#include "idapbc/expr/gave_up.hpp"

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/matching/kinetic.hpp"
#include "idapbc/model/model.hpp"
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


// Replaces f(args) -> u and D[k](f)(args) -> d_k; nullopt if not first order.
// True if the polynomial P is at most linear in the symbols `d`, jointly.
bool linear_in(const ex& P, const std::vector<symbol>& d) {
  symbol t("t");
  GiNaC::exmap scale;
  for (const auto& s : d) scale[s] = t * s;
  return P.subs(scale, GiNaC::subs_options::no_pattern).expand().degree(t) <= 1;
}

// A kinetic-energy condition (a polynomial in q, the parameters, the unknown function's
// value and derivatives) without the factors that are nonzero wherever M_d is admissible:
// powers of det(M_d), which clearing the denominators of M_d^-1 brings in, and the content
// (the gcd of the coefficients as a polynomial in the unknown's value and derivatives,
// nonzero generically).  Much cheaper than a full factorization, which is the fallback when
// the rest is not linear in the derivatives; from a factorization only the factors that
// carry the unknown are kept, without multiplicity.
ex essential_part(const ex& c, const ex& det) {
  GiNaC::exmap repl;
  ex P = c.to_polynomial(repl).expand();
  std::vector<symbol> values, derivatives;  // temporary symbols standing for f(...), D[k](f)(...)
  for (const auto& [s, v] : repl) {
    if (expr::unknown_function_calls(v).empty()) continue;
    (GiNaC::is_a<GiNaC::fderivative>(v) ? derivatives : values).push_back(GiNaC::ex_to<symbol>(s));
  }
  if (values.empty() && derivatives.empty()) return c;
  std::vector<symbol> unknowns = values;
  unknowns.insert(unknowns.end(), derivatives.begin(), derivatives.end());
  auto has_unknown = [&](const ex& e) {
    for (const auto& u : unknowns)
      if (e.has(u)) return true;
    return false;
  };
  // The content: the gcd of the coefficients of the monomials in the unknowns, smallest
  // first (their gcd is small quickly, and then cheap).
  auto without_content = [&](const ex& Q) {
    GiNaC::exmap coeffs;
    const ex terms = GiNaC::is_a<GiNaC::add>(Q) ? Q : GiNaC::lst{Q};
    for (std::size_t i = 0; i < terms.nops(); ++i) {
      const ex t = terms.op(i);
      ex mono = 1, rest = 1;
      const ex factors = GiNaC::is_a<GiNaC::mul>(t) ? t : GiNaC::lst{t};
      for (std::size_t j = 0; j < factors.nops(); ++j)
        (has_unknown(factors.op(j)) ? mono : rest) *= factors.op(j);
      coeffs[mono] += rest;
    }
    std::vector<ex> cs;
    for (const auto& [m, k] : coeffs)
      if (!k.is_zero()) cs.push_back(k);
    std::sort(cs.begin(), cs.end(),
              [](const ex& a, const ex& b) { return expr::tree_size(a) < expr::tree_size(b); });
    ex g = 0;
    for (const auto& k : cs) {
      g = g.is_zero() ? k : GiNaC::gcd(g, k);
      if (GiNaC::is_a<GiNaC::numeric>(g)) return Q;
    }
    ex q;
    return !g.is_zero() && GiNaC::divide(Q, g, q) ? q.expand() : Q;
  };
  // Powers of det(M_d)'s part that carries the unknowns, then the content.
  const ex D = without_content(det.to_polynomial(repl).expand());
  ex q;
  if (has_unknown(D) && GiNaC::is_a<GiNaC::add>(D))
    for (int k = 0; k < 16 && GiNaC::divide(P, D, q); ++k) P = q.expand();
  P = without_content(P);
  if (!linear_in(P, derivatives)) {
    const ex f = GiNaC::factor(P);
    ex keep = 1;
    const ex fs = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
    for (std::size_t i = 0; i < fs.nops(); ++i) {
      const ex b = GiNaC::is_a<GiNaC::power>(fs.op(i)) ? fs.op(i).op(0) : fs.op(i);
      if (has_unknown(b)) keep *= b;
    }
    P = keep;
  }
  return P.subs(repl, GiNaC::subs_options::no_pattern).expand();
}

std::optional<ex> to_symbols(const ex& c, const ex& call, const symbol& u, const std::vector<symbol>& d) {
  GiNaC::exmap rep;
  bool ok = true;
  std::function<void(const ex&)> walk = [&](const ex& e) {
    if (GiNaC::is_a<GiNaC::fderivative>(e)) {
      const auto& fd = GiNaC::ex_to<GiNaC::fderivative>(e);
      if (fd.get_serial() != GiNaC::ex_to<GiNaC::function>(call).get_serial()) {
        ok = false;
        return;
      }
      GiNaC::paramset ps = fd.derivatives();
      if (ps.size() != 1) {
        ok = false;
        return;
      }
      rep[e] = d[*ps.begin()];
      return;
    }
    for (std::size_t i = 0; i < e.nops(); ++i) walk(e.op(i));
  };
  walk(c);
  if (!ok) return std::nullopt;
  ex r = c.subs(rep, GiNaC::subs_options::no_pattern);
  r = r.subs(call == u, GiNaC::subs_options::no_pattern);
  if (!expr::unknown_function_calls(r).empty()) return std::nullopt;
  return r;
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
  for (auto& c : km.conditions) c = essential_part(c, det_Md);
  kin.conditions = km.conditions;

  GiNaC::exset calls;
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
  } else if (calls.size() > 1) {
    kin.status = Status::unsolved;
    kin.reason = "M_d contains several unknown functions; only one is solved for";
  } else {
    const ex call = *calls.begin();
    const std::string fname = GiNaC::ex_to<GiNaC::function>(call).get_name();
    kin.function = fname;
    bool stuck = false;  // a reason why not was found
    auto unsolved = [&](std::string reason) {
      kin.status = Status::unsolved;
      kin.reason = std::move(reason);
      stuck = true;
    };
    std::vector<symbol> args;
    for (std::size_t i = 0; i < call.nops(); ++i) {
      if (!GiNaC::is_a<symbol>(call.op(i))) {
        unsolved("the unknown function's arguments must be coordinates");
      } else {
        args.push_back(GiNaC::ex_to<symbol>(call.op(i)));
      }
    }
    symbol u(fname);
    std::vector<symbol> d;
    for (std::size_t k = 0; k < args.size(); ++k) d.emplace_back("d" + std::to_string(k));
    std::vector<matching::Pde> pdes;
    for (const auto& c : kin.conditions) {
      if (stuck) break;
      auto cs = to_symbols(c, call, u, d);
      if (!cs) {
        unsolved("the kinetic-energy conditions are not first order in " + fname);
        break;
      }
      matching::Pde p;
      p.unknown = u;
      p.variables = args;
      GiNaC::exmap dzero;
      for (const auto& di : d) dzero[di] = 0;
      for (const auto& di : d) {
        ex P = GiNaC::normal(cs->diff(di));
        if (P.has(d[0]) || (d.size() > 1 && P.has(d[1]))) {
          unsolved("the kinetic-energy conditions are not linear in the derivatives of " + fname);
        }
        p.coefficients.push_back(P);
      }
      p.rhs = GiNaC::normal(-cs->subs(dzero));
      for (const auto& q : m0.coordinates)
        if (std::find(args.begin(), args.end(), q) == args.end())
          for (const auto& e : p.coefficients)
            if (e.has(q) || p.rhs.has(q))
              unsolved("the conditions depend on " + q.get_name() + ", which " + fname +
                       " does not take as an argument");
      bool all_zero = true;
      for (const auto& e : p.coefficients)
        if (!e.is_zero()) all_zero = false;
      if (all_zero) {
        unsolved("a kinetic-energy condition is algebraic in " + fname);
      }
      p.origin = "kinetic-energy matching (J_2 eliminated)";
      pdes.push_back(p);
    }
    if (!stuck && !pdes.empty()) {
      std::vector<const matching::Pde*> ptrs;
      for (const auto& p : pdes) ptrs.push_back(&p);
      std::vector<pfaffian::System> none;
      Solved ks = solve_one(ptrs, deadline, none, out.pfaffian.matching.model.parameter_values);
      kin.pde = ks;
      if (ks.timed_out) throw Timeout();  // the conditions and what was found are kept
      // An invariant linear in u gives u = (C - B)/A.
      std::optional<std::pair<ex, ex>> family;
      for (const auto& inv : ks.invariants) {
        if (!inv.value.has(u)) continue;
        ex A = GiNaC::normal(inv.value.diff(u));
        if (A.has(u)) continue;
        ex B = GiNaC::normal(inv.value - A * u);
        if (B.has(u)) continue;
        family = std::make_pair(A, B);
        break;
      }
      // A linear PDE (the conditions free of f itself): f = Phi(invariants) + particular, of
      // which Phi = C is a family.
      if (!family && !ks.implicit && !ks.multiplier && ks.particular) family = std::make_pair(ex(1), -*ks.particular);
      // Any invariant linear in f gives a family of solutions (checked below by substitution),
      // whether or not all invariants were found.
      if (!family) {
        unsolved("no first integral of the kinetic-energy PDE is linear in " + fname);
      } else {
        // (the table is this stage's own copy of the spec's)
        const symbol C = family_constant(m0, out.pfaffian.matching.model.spec.symbols);
        ex fam = GiNaC::normal((C - family->second) / family->first);
        kin.family = fname + " = " + expr::print(fam) + " (" + C.get_name() + " constant)";
        // f and its derivatives replaced by `value` (in the KE conditions and M_d).
        auto substitution = [&](const ex& value) {
          GiNaC::exmap sub;
          sub[call] = value;
          for (std::size_t k = 0; k < args.size(); ++k) {
            GiNaC::paramset ps{static_cast<unsigned>(k)};
            sub[GiNaC::fderivative(GiNaC::ex_to<GiNaC::function>(call).get_serial(), ps,
                                   GiNaC::exvector(call.begin(), call.end()))] = value.diff(args[k]);
          }
          return sub;
        };
        auto conditions_hold = [&](const GiNaC::exmap& sub) {
          for (const auto& c : kin.conditions)
            if (!expr::vanishes(c.subs(sub, GiNaC::subs_options::no_pattern))) return false;
          return true;
        };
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
    } else if (!stuck) {
      unsolved("no kinetic-energy condition constrains " + fname);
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
    kin.J_2 = matching::solve_J2(k.matching, solved_map);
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
