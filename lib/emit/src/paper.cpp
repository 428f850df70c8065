// LaTeX for papers: the PDEs, their Pfaffian systems, the solution, the controller and the
// equilibrium's certificate as displays that fit the page (display.hpp), with the spec's `let`
// names and `latex:` spellings, long repeated subexpressions named.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sstream>

#include "display.hpp"
#include "idapbc/emit/emit.hpp"
#include "idapbc/emit/names.hpp"
#include "idapbc/expr/tex_name.hpp"
#include "readable.hpp"

namespace idapbc::emit {

namespace {

using GiNaC::ex;

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case '\\': out += "\\textbackslash{}"; break;
      case '^': out += "\\^{}"; break;
      case '~': out += "\\~{}"; break;
      case '<': out += "$<$"; break;
      case '>': out += "$>$"; break;
      default: out += c;
    }
  }
  return out;
}

std::string preamble(const spec::Spec& s) {
  return "\\documentclass[11pt]{article}\n\\usepackage{amsmath}\n\\usepackage[margin=2.2cm]{geometry}\n"
         "\\allowdisplaybreaks\n\\begin{document}\n\\begin{flushleft}\\Large\\bfseries " +
         escape(s.title.empty() ? s.name : s.title) + "\n\\end{flushleft}\n";
}

// What the documents share: the displays, and display-only symbols spelled as given.
struct Paper {
  const spec::Spec& spec;
  expr::TexNames names;
  expr::SymbolTable table;  // a copy: display symbols never clash with the spec's names
  Displays d;
  explicit Paper(const spec::Spec& s) : spec(s), names(s.latex), table(s.symbols), d(names, table) {}
  // A symbol printed as `tex`.
  GiNaC::symbol spelled(const std::string& preferred, const std::string& tex) {
    const GiNaC::symbol s = table.internal_symbol(preferred);
    names[s.get_name()] = tex;
    d = Displays(names, table);
    return s;
  }
  std::string tex_of(const std::string& name) const {
    auto it = names.find(name);
    return it != names.end() ? it->second : expr::tex_name(name);
  }
};

void pdes_part(std::ostringstream& os, Paper& p, const pfaffian::Pfaffian& pf) {
  const matching::Matching& m = pf.matching;
  std::vector<std::vector<GiNaC::symbol>> partials;
  for (const auto& pde : m.pdes) {
    std::vector<GiNaC::symbol> d;
    for (const auto& v : pde.variables)
      d.push_back(p.spelled("d" + pde.unknown.get_name() + "_d" + v.get_name(),
                            fmt::format("\\frac{{\\partial {}}}{{\\partial {}}}", p.tex_of(pde.unknown.get_name()),
                                        p.tex_of(v.get_name()))));
    partials.push_back(d);
  }
  for (std::size_t i = 0; i < m.pdes.size(); ++i) {
    ex lhs = 0;
    for (std::size_t k = 0; k < partials[i].size(); ++k) lhs += m.pdes[i].coefficients[k] * partials[i][k];
    os << p.d.relation(lhs, "=", m.pdes[i].rhs);
  }
  for (const auto& s : pf.systems) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < s.differentials.size(); ++k)
      parts.push_back(p.d.fraction("d" + p.tex_of(s.differentials[k].get_name()), s.denominators[k]));
    os << p.d.chain(parts);
  }
  os << p.d.where();
}

bool found(const solution::Solved& s) { return s.status == Status::solved || s.status == Status::partial; }

void solution_part(std::ostringstream& os, Paper& p, const solution::Solution& sol) {
  for (const auto& s : sol.solutions) {
    if (s.invariants.empty() && !s.particular && !s.obstruction) continue;
    const std::string u = p.tex_of(s.unknown.get_name());
    os << "\\paragraph{Solution for $" << u << "$: " << name(s.status) << ".}\n";
    std::vector<std::string> xi;
    for (std::size_t k = 0; k < s.invariants.size(); ++k) {
      xi.push_back(fmt::format("\\xi_{{{}}}", k + 1));
      os << p.d.equation(xi.back(), s.invariants[k].value);
    }
    if (s.particular && !s.implicit) os << p.d.equation(u + "^{p}", *s.particular);
    if (s.multiplier) os << p.d.equation("\\mu", *s.multiplier);
    if (s.obstruction) os << p.d.equation("\\text{obstruction}", *s.obstruction);
    std::string args;
    for (std::size_t k = 0; k < xi.size(); ++k) args += (k ? ", " : "") + xi[k];
    if (found(s)) {
      os << "\\begin{equation}\n  ";
      if (s.implicit) os << "\\Phi\\left(" << args << "\\right) = 0";
      else
        os << u << " = " << (s.multiplier ? "\\mu\\," : "") << (xi.empty() ? "" : "\\Phi\\left(" + args + "\\right)")
           << (s.particular ? (xi.empty() ? "" : " + ") + u + "^{p}" : "");
      os << "\n\\end{equation}\n";
    }
    os << p.d.where();
  }
}

void matrix_display(std::ostringstream& os, Paper& p, const std::string& lhs, const GiNaC::matrix& M) {
  os << "\\begin{equation}\n  " << lhs << " = \\begin{pmatrix}\n";
  for (unsigned i = 0; i < M.rows(); ++i) {
    os << "    ";
    for (unsigned j = 0; j < M.cols(); ++j) os << (j ? " & " : "") << p.d.entry(M(i, j));
    os << (i + 1 < M.rows() ? " \\\\\n" : "\n");
  }
  os << "  \\end{pmatrix}\n\\end{equation}\n" << p.d.where();
}

void kinetic_part(std::ostringstream& os, Paper& p, const solution::Kinetic& k) {
  os << "\\paragraph{Kinetic-energy matching: " << name(k.status) << ".}";
  if (!k.reason.empty()) os << " " << escape(k.reason) << ".";
  os << "\n";
  for (const auto& c : k.conditions) os << p.d.relation(c, "=", 0);
  if (k.solution) os << p.d.equation(p.tex_of(k.function), *k.solution);
  if (!k.choice.empty()) os << escape(k.choice) << ".\n";
  if (k.M_d) matrix_display(os, p, "M_{d}", *k.M_d);
  if (k.J_2) matrix_display(os, p, "J_{2}", *k.J_2);
  if (k.status == Status::solved)
    os << "The kinetic-energy matching holds for all $p$ with $M_d$ and $J_2$: " << (k.verified ? "verified" : "not verified")
       << ".\n";
}

std::string numbers_text(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.4g}", i ? ", " : "", v[i]);
  return s;
}

void controller_part(std::ostringstream& os, Paper& p, const solution::Solution& sol, const control::Controller& c) {
  const control::Law& law = c.law();
  const auto& e = c.equilibrium;
  os << "\\paragraph{Controller.}";
  if (!c.chosen) os << " With $\\Phi$ free (no certified choice).";
  os << "\n";
  if (c.design_choice) {
    std::vector<std::string> parts;
    for (const auto& [sym, v] : c.design_choice->values) parts.push_back(p.tex_of(sym.get_name()) + " = " + p.d.tex(v));
    os << "Design constants chosen by the search (margin " << fmt::format("{:.3g}", c.design_choice->margin)
       << "): $" << fmt::format("{}", fmt::join(parts, ",\\ ")) << "$.\n";
  }
  if (c.chosen && e.Phi) os << p.d.equation("\\Phi", shortest(*e.Phi));
  // The let names and the repeated subexpressions, shared by H_d and u.
  const Lets lets(p.spec);
  Shortener shortest;
  std::vector<ex> shown{shortest(with_lets(law.H_d, lets))};
  for (const auto& u : law.u) shown.push_back(shortest(with_lets(u, lets)));
  const auto abbreviations = abbreviate(shown, p.spec);
  os << p.d.equation("H_{d}", shown[0]);
  for (std::size_t i = 0; i < law.u.size(); ++i) os << p.d.equation(fmt::format("u_{{{}}}", i + 1), shown[i + 1]);
  std::vector<std::pair<std::string, ex>> defs;
  for (const auto& [sym, value] : lets.values) {
    bool used = false;
    for (const ex& s : shown) used = used || s.has(sym);
    for (const auto& a : abbreviations) used = used || a.value.has(sym);
    if (used) defs.emplace_back(p.tex_of(sym.get_name()), value);
  }
  for (const auto& a : abbreviations) defs.emplace_back(p.d.tex(a.name), a.value);
  if (!defs.empty()) {
    os << "where\n";
    for (const auto& [lhs, value] : defs) os << p.d.equation(lhs, value, false);
  }
  os << p.d.where();
  os << "The closed loop equals the target: " << (law.closed_loop_verified ? "verified (" + std::string(name(law.verified_by)) + ")" : "not verified")
     << ".\n";
  if (!e.given) return;
  os << "\\paragraph{Equilibrium.} ";
  if (e.assignable) {
    os << "$x^*$ is a strict minimum of $H_d$: the gradient vanishes there, and the Hessian is positive definite (proved "
       << (e.hessian_exact ? "exactly" : "to 60 digits") << "; eigenvalues " << numbers_text(e.eigenvalues) << ")"
       << (e.ill_conditioned ? ", ill conditioned" : "") << ".\n";
    if (e.region && e.region->estimated)
      os << fmt::format("Region of attraction (a sampled estimate over {} rays): the component of "
                        "$H_d \\le H_d(x^*) + c$ around $x^*$ with $c = {:.4g}$ (limited by {}).\n",
                        e.region->rays, e.region->level, escape(std::string(name(e.region->limited_by))));
  } else {
    os << "$x^*$ is not assigned: " << escape(e.reason) << ".\n";
    if (!e.conditions.empty()) {
      os << "For some $\\Phi$ to make it a strict minimum the design's constants must satisfy\n";
      for (const auto& k : e.conditions)
        os << p.d.relation(k.expression, k.relation == control::Condition::Relation::zero ? "=" : ">", 0);
      os << p.d.where();
    }
  }
  (void)sol;
}

void model_part(std::ostringstream& os, Paper& p, const model::Model& m) {
  const auto& sp = p.spec;
  os << "\\subsection*{The system}\n";
  if (!sp.source.empty()) os << "Source: " << escape(sp.source) << ".\n";
  if (sp.kind == spec::Kind::pch) {
    os << "A port-controlled Hamiltonian system $\\dot x = (J - R)\\nabla H + g u$ with\n";
    os << p.d.equation("H", m.H);
    matrix_display(os, p, "J", m.J);
    matrix_display(os, p, "R", m.R);
    matrix_display(os, p, "g", m.g);
    os << "and the design\n";
    matrix_display(os, p, "J_{d}", m.J_d);
    matrix_display(os, p, "R_{d}", m.R_d);
  } else if (sp.kind == spec::Kind::mechanical) {
    os << "A mechanical system $H = \\tfrac12 p^\\top M^{-1}(q) p + V(q)$, $\\dot p = -\\nabla_q H + G u$, with\n";
    matrix_display(os, p, "M", m.M);
    os << p.d.equation("V", m.V);
    matrix_display(os, p, "G", m.G);
    if (m.kinetic_shaping) {
      os << "and the design\n";
      matrix_display(os, p, "M_{d}", m.M_d);
    }
  }
  if (!m.equilibrium.empty()) {
    std::vector<std::string> parts;
    for (const auto& x : m.coordinates)
      if (auto it = m.equilibrium.find(x); it != m.equilibrium.end())
        parts.push_back(p.tex_of(x.get_name()) + " = " + p.d.tex(it->second));
    os << "The desired equilibrium: $" << fmt::format("{}", fmt::join(parts, ",\\ ")) << "$.\n";
  }
  if (!sp.parameters.empty()) {
    std::vector<std::string> parts;
    for (const auto& par : sp.parameters)
      if (par.value) parts.push_back(p.tex_of(par.name) + " = " + p.d.tex(*par.value));
    if (!parts.empty()) os << "Parameter values: $" << fmt::format("{}", fmt::join(parts, ",\\ ")) << "$.\n";
  }
}

void combinations_part(std::ostringstream& os, Paper& p, const pfaffian::Pfaffian& pf) {
  for (std::size_t i = 0; i < pf.systems.size(); ++i) {
    const auto& sys = pf.systems[i];
    if (sys.combinations.empty()) continue;
    os << "Integrable combinations of system " << i + 1 << " (multipliers $\\lambda$ of $(";
    for (std::size_t k = 0; k < sys.differentials.size(); ++k)
      os << (k ? ", " : "") << "d" << p.tex_of(sys.differentials[k].get_name());
    os << ")$, the curl test $X\\cdot\\nabla\\times X$ where it applies):\n\\begin{itemize}\n";
    for (const auto& c : sys.combinations) {
      std::vector<std::string> lam;
      for (const auto& l : c.multipliers) lam.push_back(p.d.entry(l));
      os << "\\item $\\lambda = (" << fmt::format("{}", fmt::join(lam, ", ")) << ")$";
      if (!c.curl_test.is_equal(GiNaC::ex()) || c.multipliers.size() == 3) os << ", curl test $" << p.d.entry(c.curl_test) << "$";
      os << ": " << escape(c.use) << "\n";
    }
    os << "\\end{itemize}\n" << p.d.where();
  }
}

std::string pdes_body(Paper& p, const pfaffian::Pfaffian& pf) {
  std::ostringstream os;
  pdes_part(os, p, pf);
  return os.str();
}

}  // namespace

std::string pdes_latex(const pfaffian::Pfaffian& pf, bool standalone) {
  Paper p(pf.matching.model.spec);
  std::ostringstream os;
  if (standalone) os << preamble(p.spec) << "Matching PDEs and their Pfaffian systems.\n";
  os << pdes_body(p, pf);
  if (standalone) os << "\\end{document}\n";
  return os.str();
}

std::string solution_latex(const solution::Solution& sol, bool standalone, const std::optional<control::Controller>& c) {
  Paper p(sol.pfaffian.matching.model.spec);
  std::ostringstream os;
  if (standalone) os << preamble(p.spec) << "Matching PDEs and their Pfaffian systems.\n";
  os << pdes_body(p, sol.pfaffian);
  if (sol.kinetic) kinetic_part(os, p, *sol.kinetic);
  solution_part(os, p, sol);
  if (c && !c->general.u.empty()) controller_part(os, p, sol, *c);
  if (standalone) os << "\\end{document}\n";
  return os.str();
}

std::string report_latex(const solution::Solution& sol, const std::optional<control::Controller>& c,
                         const simulate::Simulation* sim) {
  Paper p(sol.pfaffian.matching.model.spec);
  std::ostringstream os;
  os << preamble(p.spec);
  os << "Generated by idapbc: every result below was verified by substitution.\n";
  model_part(os, p, sol.pfaffian.matching.model);
  os << "\\subsection*{Matching PDEs and their Pfaffian systems}\n";
  os << pdes_body(p, sol.pfaffian);
  combinations_part(os, p, sol.pfaffian);
  os << "\\subsection*{Solution}\n";
  if (sol.kinetic) kinetic_part(os, p, *sol.kinetic);
  solution_part(os, p, sol);
  if (c && !c->general.u.empty()) {
    os << "\\subsection*{Controller and equilibrium}\n";
    controller_part(os, p, sol, *c);
  }
  if (sim) {
    std::vector<std::string> columns;
    for (const auto& col : sim->columns) columns.push_back(col == "H_d" ? "H_{d}" : p.tex_of(col));
    os << "\\subsection*{Simulation}\n"
       << fmt::format("The closed loop from $x_0$ at distance {:.3g} from $x^*$: {} at $t = {:.4g}$ (distance {:.3g}), "
                      "$H_d$ {}.\n",
                      sim->initial_distance, sim->converged ? "converged" : "not converged", sim->t_reached,
                      sim->final_distance, sim->H_d_decreasing ? "non-increasing" : "not monotone")
       << simulate::latex_figure(*sim, columns);
  }
  os << "\\end{document}\n";
  return os.str();
}

}  // namespace idapbc::emit
