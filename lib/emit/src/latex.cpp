// LaTeX output: an align environment of the PDEs and their Pfaffian
// systems, with symbols spelt as in a paper (x_{1}, \theta, \lambda_{3}).
#include <fmt/format.h>

#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/tex_name.hpp"

namespace idapbc::emit {

std::string to_latex(const GiNaC::ex& e) { return expr::print(e, expr::Style::latex); }

namespace {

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
      default: out += c;
    }
  }
  return out;
}

// sum_i P_i du/dx_i with the partial derivatives as placeholder symbols.
std::string lhs(const matching::Pde& pde) {
  const std::string u = expr::tex_name(pde.unknown.get_name());
  std::vector<std::string> d;
  for (const auto& v : pde.variables)
    d.push_back(fmt::format("\\frac{{\\partial {}}}{{\\partial {}}}", u,
                            expr::tex_name(v.get_name())));
  return linear_form(pde.coefficients, d, true);
}

}  // namespace

std::string pdes_latex(const pfaffian::Pfaffian& p, bool standalone) {
  const matching::Matching& m = p.matching;
  std::ostringstream os;
  if (standalone) {
    os << "\\documentclass{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n"
       << "\\begin{document}\n";
    os << "\\section*{" << escape(m.model.spec.title.empty() ? m.model.spec.name : m.model.spec.title)
       << "}\n";
    os << "Matching PDEs and their Pfaffian systems.\n";
  }
  os << "\\begin{align}\n";
  for (std::size_t i = 0; i < m.pdes.size(); ++i) {
    const auto& pde = m.pdes[i];
    os << "  " << lhs(pde) << " &= " << to_latex(pde.rhs) << " \\\\\n";
  }
  for (std::size_t i = 0; i < p.systems.size(); ++i) {
    const auto& s = p.systems[i];
    os << "  ";
    for (std::size_t k = 0; k < s.differentials.size(); ++k) {
      os << (k == 0 ? "" : (k == 1 ? " &= " : " = "));
      os << fmt::format("\\frac{{d{}}}{{{}}}", expr::tex_name(s.differentials[k].get_name()),
                        to_latex(s.denominators[k]));
    }
    os << (i + 1 < p.systems.size() ? " \\\\\n" : "\n");
  }
  os << "\\end{align}\n";
  if (standalone) os << "\\end{document}\n";
  return os.str();
}

}  // namespace idapbc::emit
