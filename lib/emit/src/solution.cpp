// Output of the solve stage: JSON (SPEC.md), text, LaTeX.
#include <fmt/format.h>

#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/tex_name.hpp"

namespace idapbc::emit {

namespace {

std::string vars_of(const solution::Solved& s) {
  std::string v;
  for (const auto& x : s.variables) v += (v.empty() ? "" : ", ") + x.get_name();
  return v;
}

}  // namespace

nlohmann::json solution_json(const solution::Solution& sol) {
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
  j["status"] = sol.status();
  j["solutions"] = nlohmann::json::array();
  for (const auto& s : sol.solutions) {
    nlohmann::json e;
    e["unknown"] = s.unknown.get_name();
    e["status"] = s.status;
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
    if (s.status == "solved" || s.status == "partial") e["general"] = solution::general_solution(s);
    if (s.obstruction) e["obstruction"] = to_string(*s.obstruction);
    e["verified"] = s.verified && (s.status == "solved" || s.status == "partial");
    if (e["verified"]) e["verified_by"] = s.verified_by;
    j["solutions"].push_back(e);
    if (s.obstruction) j["obstruction"] = to_string(*s.obstruction);
  }
  j["timing_ms"] = sol.milliseconds;
  return j;
}

std::string solution_text(const solution::Solution& sol) {
  std::ostringstream os;
  os << pdes_text(sol.pfaffian);
  for (const auto& s : sol.solutions) {
    os << fmt::format("status: {}{}\n", s.status, s.reason.empty() ? "" : " (" + s.reason + ")");
    os << fmt::format("  closure rank {}, {} invariant{} expected in ({})\n", s.closure_rank,
                      s.expected_invariants, s.expected_invariants == 1 ? "" : "s", vars_of(s));
    for (const auto& inv : s.invariants)
      os << "  invariant: " << to_string(inv.value) << "    [" << inv.method << "]\n";
    if (s.particular)
      os << "  particular: " << to_string(*s.particular) << "    [" << s.particular_method << "]\n";
    if (s.obstruction) os << "  obstruction: " << to_string(*s.obstruction) << "\n";
    if (s.status == "solved" || s.status == "partial") {
      os << "  general: " << (s.implicit ? "" : s.unknown.get_name() + " = ")
         << solution::general_solution(s) << "\n";
      os << "  verified: " << (s.verified ? "yes (" + s.verified_by + ")" : "no") << "\n";
    }
  }
  os << fmt::format("time: {:.1f} ms\n", sol.milliseconds);
  return os.str();
}

std::string solution_latex(const solution::Solution& sol, bool standalone) {
  std::ostringstream os;
  std::string pdes = pdes_latex(sol.pfaffian, standalone);
  std::size_t end = pdes.rfind("\\end{document}");
  os << (end == std::string::npos ? pdes : pdes.substr(0, end));
  for (const auto& s : sol.solutions) {
    if (s.invariants.empty() && !s.particular && !s.obstruction) continue;
    os << "\\begin{align}\n";
    std::vector<std::string> lines;
    for (std::size_t k = 0; k < s.invariants.size(); ++k)
      lines.push_back(fmt::format("  \\xi_{{{}}} &= {}", k + 1, to_latex(s.invariants[k].value)));
    const std::string u = expr::tex_name(s.unknown.get_name());
    if (s.particular) lines.push_back(fmt::format("  {}^{{p}} &= {}", u, to_latex(*s.particular)));
    if (s.obstruction) lines.push_back(fmt::format("  \\text{{obstruction}} &= {}", to_latex(*s.obstruction)));
    if (s.status == "solved" || s.status == "partial")
      lines.push_back(fmt::format("  {} &= {}", s.implicit ? "0" : u,
                                  s.implicit ? solution::general_solution(s, expr::Style::latex).substr(0, solution::general_solution(s, expr::Style::latex).size() - 4)
                                             : solution::general_solution(s, expr::Style::latex)));
    for (std::size_t k = 0; k < lines.size(); ++k) os << lines[k] << (k + 1 < lines.size() ? " \\\\\n" : "\n");
    os << "\\end{align}\n";
  }
  if (standalone) os << "\\end{document}\n";
  return os.str();
}

}  // namespace idapbc::emit
