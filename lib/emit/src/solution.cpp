// Output of the solve stage: JSON (SPEC.md), text, LaTeX.
#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "readable.hpp"
#include "idapbc/emit/names.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/tex_name.hpp"

namespace idapbc::emit {

namespace {

// A solution with something to show: the general solution, its verification.
bool found(const solution::Solved& s) { return s.status == Status::solved || s.status == Status::partial; }

// "yes (symbolic)" or "no".
std::string yes_by(bool verified, Evidence by) { return verified ? "yes (" + std::string(name(by)) + ")" : "no"; }

std::string vars_of(const solution::Solved& s) {
  std::string v;
  for (const auto& x : s.variables) v += (v.empty() ? "" : ", ") + x.get_name();
  return v;
}

// How the region of attraction was sampled (region.hpp), for people.
std::string region_method(const control::Region& r) {
  return fmt::format("{} rays from x* in the box |x_i - x*_i| <= {:g} max(|x*_i|, 1), each to its first invalid "
                     "point or to where H_d stops increasing; c = {:.6g} x the smallest level met",
                     r.rays, r.radius, r.limit_level > 0 ? r.level / r.limit_level : 0.0);
}

nlohmann::json region_json(const control::Region& r, const std::vector<GiNaC::symbol>& x) {
  nlohmann::json j;
  j["estimated"] = r.estimated;
  if (!r.estimated) {
    j["reason"] = r.reason;
    return j;
  }
  j["level"] = r.level;
  j["limit_level"] = r.limit_level;
  j["limited_by"] = name(r.limited_by);
  if (r.limit_expression) j["limit_expression"] = to_string(*r.limit_expression);
  nlohmann::json box = nlohmann::json::object(), at = nlohmann::json::object();
  for (std::size_t i = 0; i < x.size(); ++i) {
    box[x[i].get_name()] = nlohmann::json::array({r.lo[i], r.hi[i]});
    at[x[i].get_name()] = r.boundary_point[i];
  }
  j["box"] = box;
  j["boundary_point"] = at;
  j["rays"] = r.rays;
  j["samples"] = r.samples;
  j["radius"] = r.radius;
  j["method"] = region_method(r);
  return j;
}

// One line: the level, what limited it, the box.
std::string region_text(const control::Region& r, const std::vector<GiNaC::symbol>& x) {
  if (!r.estimated) return "region of attraction: not estimated (" + r.reason + ")";
  std::string box;
  for (std::size_t i = 0; i < x.size(); ++i)
    box += fmt::format("{}{} in [{:.6g}, {:.6g}]", i ? ", " : "", x[i].get_name(), r.lo[i], r.hi[i]);
  std::string what(name(r.limited_by));
  if (r.limit_expression) what += " (" + to_string(*r.limit_expression) + ")";
  return fmt::format("region of attraction (estimate): H_d <= H_d(x*) + {:.6g} (a margin below {:.6g}, where a "
                     "sampled ray met: {}); box {}; sampled {} rays from x* ({} evaluations)",
                     r.level, r.limit_level, what, box, r.rays, r.samples);
}

nlohmann::json matrix_json(const GiNaC::matrix& m) {
  nlohmann::json a = nlohmann::json::array();
  for (unsigned i = 0; i < m.rows(); ++i) {
    nlohmann::json r = nlohmann::json::array();
    for (unsigned c = 0; c < m.cols(); ++c) r.push_back(to_string(m(i, c)));
    a.push_back(r);
  }
  return a;
}

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(x);
  return a;
}

// A chosen constant for people: a decimal when it is one exactly (-1.4, not -(7/5)), else as the
// input syntax writes it.
std::string value_text(const GiNaC::numeric& v) {
  if (!v.is_rational() || v.is_integer()) return to_string(v);
  GiNaC::numeric d = v.denom();
  int twos = 0, fives = 0;
  while (GiNaC::irem(d, 2).is_zero()) d = d / 2, ++twos;
  while (GiNaC::irem(d, 5).is_zero()) d = d / 5, ++fives;
  if (!d.is_equal(1)) return to_string(v);
  const int places = std::max(twos, fives);
  const GiNaC::numeric scaled = GiNaC::abs(v) * GiNaC::numeric(10).power(places);
  std::string digits = to_string(scaled);
  if (digits.size() <= static_cast<std::size_t>(places)) digits.insert(0, places + 1 - digits.size(), '0');
  digits.insert(digits.size() - places, ".");
  return (v.is_negative() ? "-" : "") + digits;
}

nlohmann::json equilibrium_json(const control::Equilibrium& e) {
  nlohmann::json j;
  j["assignable"] = e.assignable;
  if (!e.reason.empty()) j["reason"] = e.reason;
  if (!e.given) return j;
  nlohmann::json x = nlohmann::json::object();
  for (const auto& s : e.coordinates) {
    auto it = e.point.find(s);
    if (it != e.point.end()) x[s.get_name()] = to_string(it->second);
  }
  j["x"] = x;
  j["invariants_at_x"] = nlohmann::json::array();
  for (std::size_t k = 0; k < e.xi_star.size(); ++k)
    j["invariants_at_x"].push_back(nlohmann::json{{"name", e.xi[k].get_name()}, {"value", to_string(e.xi_star[k])}});
  if (e.Phi) {
    j["Phi"] = to_string(*e.Phi);
    j["Phi_source"] = e.user_Phi ? "spec" : "chosen";
  }
  if (!e.a.empty()) {
    j["a"] = nlohmann::json::array();
    for (const auto& a : e.a) j["a"].push_back(to_string(a));
  }
  if (e.kappa) j["kappa"] = to_string(*e.kappa);
  if (e.hessian_positive && *e.hessian_positive) {
    j["hessian_proof"] = e.hessian_exact ? "exact" : "60 digits";
    j["ill_conditioned"] = e.ill_conditioned;
  }
  j["grad_zero"] = e.grad_zero ? nlohmann::json(*e.grad_zero) : nlohmann::json(nullptr);
  if (e.grad_zero && *e.grad_zero) j["grad_zero_verified_by"] = name(e.grad_verified_by);
  j["hessian_positive"] = e.hessian_positive ? nlohmann::json(*e.hessian_positive) : nlohmann::json(nullptr);
  if (!e.eigenvalues.empty()) j["hessian_eigenvalues"] = numbers(e.eigenvalues);
  if (e.margin) j["margin"] = *e.margin;
  if (e.kappa_given) j["kappa_source"] = "spec";
  if (!e.assignable) j["proved"] = e.proved;
  if (!e.conditions.empty()) {
    j["conditions"] = nlohmann::json::array();
    for (const auto& c : e.conditions) {
      nlohmann::json cj{{"expression", to_string(c.expression)},
                        {"relation", c.relation == control::Condition::Relation::zero ? "=" : ">"},
                        {"what", c.what}};
      if (!c.bound.empty()) cj["bound"] = c.bound;
      cj["holds"] = c.holds ? nlohmann::json(*c.holds) : nlohmann::json(nullptr);
      j["conditions"].push_back(cj);
    }
  }
  if (!e.restricted_hessian.empty()) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& row : e.restricted_hessian) r.push_back(numbers(row));
    j["restricted_hessian"] = r;
    j["restricted_eigenvalues"] = numbers(e.restricted_eigenvalues);
  }
  if (e.region) j["region"] = region_json(*e.region, e.coordinates);
  return j;
}

}  // namespace

nlohmann::json solution_json(const solution::Solution& sol, const std::optional<control::Controller>& c,
                             Stage limit) {
  nlohmann::json j = pdes_json(sol.pfaffian);
  // The Pfaffian combinations with their curl test values.
  for (std::size_t i = 0; i < sol.pfaffian.systems.size(); ++i) {
    auto& combos = j["pfaffian"][i]["combinations"];
    combos = nlohmann::json::array();
    for (const auto& c : sol.pfaffian.systems[i].combinations) {
      nlohmann::json cj;
      cj["multipliers"] = nlohmann::json::array();
      for (const auto& l : c.multipliers) cj["multipliers"].push_back(to_string(l));
      cj["curl_test"] = c.curl_test.is_equal(GiNaC::ex()) && c.multipliers.size() != 3
                            ? nlohmann::json(nullptr)
                            : nlohmann::json(to_string(c.curl_test));
      cj["use"] = c.use;
      combos.push_back(cj);
    }
  }
  j["status"] = name(sol.status());
  if (limit != Stage::none) j["time_limit_reached"] = name(limit);
  j["solutions"] = nlohmann::json::array();
  for (const auto& s : sol.solutions) {
    nlohmann::json e;
    e["unknown"] = s.unknown.get_name();
    e["status"] = name(s.status);
    if (!s.reason.empty()) e["reason"] = s.reason;
    e["variables"] = nlohmann::json::array();
    for (const auto& v : s.variables) e["variables"].push_back(v.get_name());
    e["implicit"] = s.implicit;
    e["closure_rank"] = s.closure_rank;
    e["expected_invariants"] = s.expected_invariants;
    e["invariants"] = nlohmann::json::array();
    e["invariant_methods"] = nlohmann::json::array();
    for (const auto& inv : s.invariants) {
      e["invariants"].push_back(to_string(inv.value));
      e["invariant_methods"].push_back(inv.method);
    }
    e["particular"] = s.particular ? nlohmann::json(to_string(*s.particular)) : nlohmann::json(nullptr);
    if (s.particular) e["particular_method"] = s.particular_method;
    if (found(s) && (s.particular || s.implicit))
      e["general"] = solution::general_solution(s);
    if (s.obstruction) e["obstruction"] = to_string(*s.obstruction);
    e["verified"] = s.verified;
    if (e["verified"]) e["verified_by"] = name(s.verified_by);
    j["solutions"].push_back(e);
    if (s.obstruction) j["obstruction"] = to_string(*s.obstruction);
  }
  const auto& model = sol.pfaffian.matching.model;
  if (model.spec.kind == spec::Kind::mechanical && !sol.kinetic) {
    // Potential shaping only: M_d = M, J_2 = 0.
    j["M_d"] = matrix_json(model.M_d);
    j["J_2"] = matrix_json(GiNaC::matrix(model.M_d.rows(), model.M_d.cols()));
    if (!sol.solutions.empty() && sol.solutions.back().particular &&
        found(sol.solutions.back()))
      j["V_d"] = solution::general_solution(sol.solutions.back());
  }
  if (sol.kinetic) {
    const auto& k = *sol.kinetic;
    nlohmann::json kj;
    kj["status"] = name(k.status);
    if (!k.reason.empty()) kj["reason"] = k.reason;
    kj["conditions"] = nlohmann::json::array();
    for (const auto& c : k.conditions) kj["conditions"].push_back(to_string(c));
    if (!k.function.empty()) kj["unknown"] = k.function;
    if (k.pde) {
      kj["invariants"] = nlohmann::json::array();
      for (const auto& inv : k.pde->invariants) kj["invariants"].push_back(to_string(inv.value));
      kj["pde_status"] = name(k.pde->status);
    }
    if (!k.family.empty()) kj["family"] = k.family;
    if (k.solution) kj["solution"] = to_string(*k.solution);
    if (!k.choice.empty()) kj["choice"] = k.choice;
    if (k.constant) kj["constant"] = k.constant->get_name();  // still free (no controller stage)
    if (!k.candidates.empty()) {
      kj["admissible_constants"] = nlohmann::json::array();
      for (const auto& v : k.candidates)
        kj["admissible_constants"].push_back(v.is_integer() ? nlohmann::json(v.to_long()) : nlohmann::json(to_string(v)));
    }
    if (!k.functions.empty()) {
      kj["functions"] = nlohmann::json::object();
      for (const auto& [f, v] : k.functions) kj["functions"][f] = to_string(v);
    }
    if (!k.constants.empty()) {
      kj["constants"] = nlohmann::json::array();
      for (const auto& c : k.constants) {
        nlohmann::json cj{{"name", c.symbol.get_name()}, {"role", c.role}};
        if (auto it = model.parameter_values.find(c.symbol); it != model.parameter_values.end())
          cj["value"] = to_string(it->second);
        kj["constants"].push_back(cj);
      }
    }
    if (!k.free.empty()) kj["free"] = k.free;
    if (!k.steps.empty()) kj["steps"] = k.steps;
    if (k.J_2) kj["J_2_free"] = k.J2_free;
    if (k.M_d) j["M_d"] = matrix_json(*k.M_d);
    if (k.J_2) j["J_2"] = matrix_json(*k.J_2);
    if (k.M_d_positive) kj["M_d_positive_at_equilibrium"] = *k.M_d_positive;
    kj["verified"] = k.verified;
    j["kinetic"] = kj;
    if (!sol.solutions.empty() && sol.solutions.back().status != Status::unsolved && sol.solutions.back().particular)
      j["V_d"] = solution::general_solution(sol.solutions.back());
  }
  if (c && !c->general.u.empty()) {
    const control::Law& law = c->law();
    const Lets lets(model.spec);
    Shortener shortest;
    j["H_d"] = shortest.text(with_lets(law.H_d, lets));
    nlohmann::json cj;
    cj["u"] = nlohmann::json::array();
    for (const auto& u : law.u) cj["u"].push_back(shortest.text(with_lets(u, lets)));
    cj["closed_loop_verified"] = law.closed_loop_verified;
    if (law.closed_loop_verified) cj["verified_by"] = name(law.verified_by);
    cj["Phi"] = c->equilibrium.Phi && c->chosen ? to_string(*c->equilibrium.Phi)
                                                : "free: any smooth function of the invariants";
    cj["H_d_general"] = to_string(with_lets(c->general.H_d, lets));
    cj["u_general"] = nlohmann::json::array();
    for (const auto& u : c->general.u) cj["u_general"].push_back(to_string(with_lets(u, lets)));
    j["controller"] = cj;
    j["equilibrium"] = equilibrium_json(c->equilibrium);
  }
  if (c && c->design_choice) {
    const auto& d = *c->design_choice;
    nlohmann::json v = nlohmann::json::object(), x = nlohmann::json::object();
    for (const auto& [sym, val] : d.values) {
      v[sym.get_name()] = val.to_double();
      x[sym.get_name()] = value_text(val);
    }
    j["design_choice"] = {{"values", v}, {"exact", x}, {"margin", d.margin}, {"method", d.method}};
  }
  const auto& ex = model.spec.expect;
  if (ex.status || ex.invariants || ex.assignable) {
    nlohmann::json e = nlohmann::json::object();
    if (ex.status) e["status"] = *ex.status;
    if (ex.invariants) e["invariants"] = *ex.invariants;
    if (ex.assignable) e["assignable"] = *ex.assignable;
    j["expect"] = e;
  }
  j["timing_ms"] = sol.milliseconds;
  return j;
}

nlohmann::json simulation_json(const simulate::Simulation& s) {
  nlohmann::json j;
  j["status"] = s.status;
  if (!s.reason.empty()) j["reason"] = s.reason;
  j["t_end"] = s.t_end;
  j["t_reached"] = s.t_reached;
  j["start"] = name(s.start);
  j["x0"] = numbers(s.x0);
  j["x_star"] = numbers(s.x_star);
  j["initial_distance"] = s.initial_distance;
  j["final_distance"] = s.final_distance;
  j["converged"] = s.converged;
  j["H_d_initial"] = s.H_d_initial;
  j["H_d_final"] = s.H_d_final;
  j["H_d_decreasing"] = s.H_d_decreasing;
  j["evaluations"] = s.evaluations;
  j["samples"] = s.rows.size();
  return j;
}

std::string simulation_text(const simulate::Simulation& s) {
  std::ostringstream os;
  os << fmt::format("simulation: {}{} (t = 0 .. {:.4g}, {} evaluations)\n", s.status,
                    s.reason.empty() ? "" : " (" + s.reason + ")", s.t_reached, s.evaluations);
  auto vec = [](const std::vector<double>& v) {
    std::string r;
    for (double x : v) r += (r.empty() ? "" : ", ") + fmt::format("{:.6g}", x);
    return "[" + r + "]";
  };
  os << "  start: "
     << (s.start == simulate::Start::region_boundary ? "on the boundary of the region-of-attraction estimate"
         : s.start == simulate::Start::given         ? "x0 as given"
                                                     : "x* perturbed")
     << "\n";
  os << "  x0 = " << vec(s.x0) << ", x* = " << vec(s.x_star) << "\n";
  os << fmt::format("  distance to x*: {:.6g} -> {:.6g}  ({})\n", s.initial_distance, s.final_distance,
                    s.converged ? "converged" : "not converged");
  os << fmt::format("  H_d: {:.10g} -> {:.10g}  ({})\n", s.H_d_initial, s.H_d_final,
                    s.H_d_decreasing ? "non-increasing" : "NOT monotone");
  return os.str();
}

std::string solution_text(const solution::Solution& sol, const std::optional<control::Controller>& c,
                          Stage limit) {
  std::ostringstream os;
  const auto& model = sol.pfaffian.matching.model;
  os << pdes_text(sol.pfaffian);
  for (const auto& s : sol.solutions) {
    os << fmt::format("status: {}{}\n", name(s.status), s.reason.empty() ? "" : " (" + s.reason + ")");
    os << fmt::format("  closure rank {}, {} invariant{} expected in ({})\n", s.closure_rank,
                      s.expected_invariants, s.expected_invariants == 1 ? "" : "s", vars_of(s));
    for (const auto& inv : s.invariants)
      os << "  invariant: " << to_string(inv.value) << "    [" << inv.method << "]\n";
    if (s.particular)
      os << "  particular: " << to_string(*s.particular) << "    [" << s.particular_method << "]\n";
    if (s.obstruction) os << "  obstruction: " << to_string(*s.obstruction) << "\n";
    if (found(s) && (s.particular || s.implicit)) {
      os << "  general: " << (s.implicit ? "" : s.unknown.get_name() + " = ")
         << solution::general_solution(s) << "\n";
      os << "  verified: " << yes_by(s.verified, s.verified_by) << "\n";
    }
  }
  if (sol.kinetic) {
    const auto& k = *sol.kinetic;
    os << "kinetic-energy matching: " << name(k.status) << (k.reason.empty() ? "" : " (" + k.reason + ")") << "\n";
    for (const auto& c : k.conditions) os << "  condition: " << to_string(c) << " = 0\n";
    if (!k.family.empty()) os << "  family: " << k.family << "\n";
    if (k.solution) os << "  chosen: " << k.function << " = " << to_string(*k.solution) << "  [" << k.choice << "]\n";
    for (const auto& step : k.steps) os << "  step: " << step << "\n";
    for (const auto& [f, v] : k.functions) os << "  solved: " << f << " = " << to_string(v) << "\n";
    for (const auto& c : k.constants) {
      auto it = model.parameter_values.find(c.symbol);
      os << "  constant: " << c.symbol.get_name()
         << (it != model.parameter_values.end() ? " = " + to_string(it->second) : std::string()) << "  [" << c.role
         << "]\n";
    }
    if (!k.free.empty()) os << "  free (taken constant): " << fmt::format("{}", fmt::join(k.free, ", ")) << "\n";
    if (!k.functions.empty() && !k.choice.empty()) os << "  constants: " << k.choice << "\n";
    if (k.J_2 && !k.J2_free.empty())
      os << "  J_2: its parameters " << fmt::format("{}", fmt::join(k.J2_free, ", "))
         << " are left free by the matching and taken 0\n";
    if (k.M_d_positive) os << "  M_d positive definite at the equilibrium: " << (*k.M_d_positive ? "yes" : "no") << "\n";
    if (k.status == Status::solved) os << "  verified (for all p, with J_2): " << (k.verified ? "yes" : "no") << "\n";
  }
  if (c && !c->general.u.empty()) {
    const auto& e = c->equilibrium;
    const control::Law& law = c->law();
    if (c->design_choice) {
      os << "design choice:";
      for (const auto& [sym, val] : c->design_choice->values) os << " " << sym.get_name() << " = " << value_text(val);
      os << fmt::format("  [margin {:.4g}; {}]\n", c->design_choice->margin, c->design_choice->method);
    }
    if (c->chosen && e.Phi)
      os << "Phi = " << to_string(shortest(*e.Phi))
         << (e.user_Phi     ? "    [from the spec]\n"
             : e.kappa_given ? "    [chosen: kappa = " + to_string(*e.kappa) + " from design.kappa]\n"
                             : "    [chosen: kappa = " + to_string(*e.kappa) + ", a power of ten by the conditioning of the Hessian]\n");
    // For people: the spec's let names, and long subexpressions that repeat named (the JSON
    // gives every expression in full).
    const spec::Spec& sp = sol.pfaffian.matching.model.spec;
    const Lets lets(sp);
    Shortener shortest;
    std::vector<GiNaC::ex> shown{shortest(with_lets(law.H_d, lets))};
    for (const auto& u : law.u) shown.push_back(shortest(with_lets(u, lets)));
    const auto where = abbreviate(shown, sp);
    os << "H_d = " << to_string(shown[0]) << "\n";
    for (std::size_t i = 0; i < law.u.size(); ++i) os << "u[" << i + 1 << "] = " << to_string(shown[i + 1]) << "\n";
    for (const auto& w : where) os << "  where " << w.name.get_name() << " = " << to_string(w.value) << "\n";
    os << "closed loop = target: " << yes_by(law.closed_loop_verified, law.verified_by) << "\n";
    os << "equilibrium: " << (e.assignable ? "assigned" : "not assigned");
    if (!e.reason.empty()) os << " (" << e.reason << ")";
    os << "\n";
    for (const auto& k : e.conditions)
      os << "  condition: " << to_string(k.expression)
         << (k.relation == control::Condition::Relation::zero ? " = 0" : " > 0")
         << (k.bound.empty() ? "" : ", i.e. " + k.bound) << "  [" << k.what
         << (k.holds ? (*k.holds ? "; holds" : "; fails") + std::string(" at the spec's values") : "") << "]\n";
    if (e.grad_zero) os << "  grad H_d(x*) = 0: " << yes_by(*e.grad_zero, e.grad_verified_by) << "\n";
    if (!e.eigenvalues.empty()) {
      os << "  Hessian eigenvalues at x*:";
      for (double v : e.eigenvalues) os << fmt::format(" {:.6g}", v);
      if (e.hessian_positive && *e.hessian_positive)
        os << "  (positive definite: proved " << (e.hessian_exact ? "exactly" : "to 60 digits")
           << (e.ill_conditioned ? "; ill conditioned" : "") << ")";
      os << "\n";
    }
    if (e.region) os << "  " << region_text(*e.region, e.coordinates) << "\n";
  }
  if (limit != Stage::none)
    os << "time limit reached in the " << name(limit) << " stage; what was found before it is shown\n";
  os << fmt::format("time: {:.1f} ms\n", sol.milliseconds);
  return os.str();
}

}  // namespace idapbc::emit
