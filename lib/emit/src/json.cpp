// JSON output of the pdes stage (SPEC.md, "Output").
#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "idapbc/emit/names.hpp"
#include "idapbc/expr/print.hpp"

namespace idapbc::emit {

std::string to_string(const GiNaC::ex& e) { return expr::print(e); }

namespace {

std::string ratio(const GiNaC::symbol& d, const GiNaC::ex& den) {
  return "d" + d.get_name() + "/(" + to_string(den) + ")";
}

nlohmann::json location(const SourceLocation& w) {
  return {{"file", w.file}, {"line", w.line}, {"column", w.column}, {"path", w.path}};
}

}  // namespace

nlohmann::json pdes_json(const pfaffian::Pfaffian& p) {
  const matching::Matching& m = p.matching;
  const spec::Spec& s = m.model.spec;
  nlohmann::json j;
  j["name"] = s.name;
  if (!s.title.empty()) j["title"] = s.title;
  if (!s.source.empty()) j["source"] = s.source;
  j["kind"] = spec::id(s.kind);
  j["status"] = name(Status::derived);
  if (s.kind != spec::Kind::pde) {
    nlohmann::json a = nlohmann::json::array();
    for (unsigned i = 0; i < m.annihilator.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (unsigned k = 0; k < m.annihilator.cols(); ++k) row.push_back(to_string(m.annihilator(i, k)));
      a.push_back(row);
    }
    j[s.kind == spec::Kind::pch ? "g_perp" : "G_perp"] = a;
  }
  j["pdes"] = nlohmann::json::array();
  for (const auto& pde : m.pdes) {
    nlohmann::json e;
    e["unknown"] = pde.unknown.get_name();
    e["variables"] = nlohmann::json::array();
    for (const auto& v : pde.variables) e["variables"].push_back(v.get_name());
    e["coefficients"] = nlohmann::json::array();
    for (const auto& c : pde.coefficients) e["coefficients"].push_back(to_string(c));
    e["rhs"] = to_string(pde.rhs);
    e["origin"] = pde.origin;
    j["pdes"].push_back(e);
  }
  j["pfaffian"] = nlohmann::json::array();
  for (std::size_t i = 0; i < p.systems.size(); ++i) {
    const auto& sys = p.systems[i];
    nlohmann::json e;
    e["pde"] = i;
    e["ratios"] = nlohmann::json::array();
    for (std::size_t k = 0; k < sys.differentials.size(); ++k)
      e["ratios"].push_back(ratio(sys.differentials[k], sys.denominators[k]));
    e["combinations"] = nlohmann::json::array();
    for (const auto& c : sys.combinations) {
      nlohmann::json cj;
      cj["multipliers"] = nlohmann::json::array();
      for (const auto& l : c.multipliers) cj["multipliers"].push_back(to_string(l));
      cj["curl_test"] = to_string(c.curl_test);
      cj["use"] = c.use;
      e["combinations"].push_back(cj);
    }
    j["pfaffian"].push_back(e);
  }
  j["warnings"] = nlohmann::json::array();
  for (const auto& w : m.model.diagnostics.warnings)
    j["warnings"].push_back({{"id", w.id}, {"message", w.message}, {"location", location(w.where)}});
  return j;
}

}  // namespace idapbc::emit
