// Plain-text output for people at a terminal.
#include <fmt/format.h>

#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/print.hpp"

namespace idapbc::emit {

std::string linear_form(const std::vector<GiNaC::ex>& coefficients,
                        const std::vector<std::string>& derivatives, bool latex) {
  std::string out;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const GiNaC::ex& c = coefficients[i];
    if (c.is_zero()) continue;
    bool negative = false;
    GiNaC::ex a = c;
    if (!GiNaC::is_a<GiNaC::add>(c) && expr::leading_minus(c)) {
      negative = true;
      a = -c;
    }
    std::string term;
    if (a == 1) {
      term = derivatives[i];
    } else {
      std::string s = latex ? to_latex(a) : to_string(a);
      if (GiNaC::is_a<GiNaC::add>(a)) s = latex ? "\\left(" + s + "\\right)" : "(" + s + ")";
      term = s + (latex ? " " : "*") + derivatives[i];
    }
    if (out.empty()) out = negative ? "-" + term : term;
    else out += (negative ? " - " : " + ") + term;
  }
  return out.empty() ? "0" : out;
}

std::string pdes_text(const pfaffian::Pfaffian& p) {
  const matching::Matching& m = p.matching;
  const spec::Spec& s = m.model.spec;
  std::ostringstream os;
  std::string vars;
  for (const auto& v : m.model.coordinates) vars += (vars.empty() ? "" : ", ") + v.get_name();
  os << fmt::format("{}: {} matching PDE{} in {}({})\n", s.name, m.pdes.size(),
                    m.pdes.size() == 1 ? "" : "s", m.unknown.get_name(), vars);
  for (std::size_t i = 0; i < m.pdes.size(); ++i) {
    const auto& pde = m.pdes[i];
    std::vector<std::string> d;
    for (const auto& v : pde.variables)
      d.push_back("d" + pde.unknown.get_name() + "/d" + v.get_name());
    os << fmt::format("  [{}] {} = {}\n", i + 1, linear_form(pde.coefficients, d, false),
                      to_string(pde.rhs));
    os << "      from " << pde.origin << "\n";
    const auto& sys = p.systems[i];
    os << "      Pfaffian: ";
    for (std::size_t k = 0; k < sys.differentials.size(); ++k)
      os << (k ? " = " : "") << "d" << sys.differentials[k].get_name() << "/("
         << to_string(sys.denominators[k]) << ")";
    os << "\n";
  }
  return os.str();
}

}  // namespace idapbc::emit
