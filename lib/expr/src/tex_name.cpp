// LaTeX names for identifiers, so emitted formulas read as in a paper.
#include "idapbc/expr/tex_name.hpp"

#include <array>
#include <cctype>
#include <string_view>

namespace idapbc::expr {

namespace {
constexpr std::array<std::string_view, 35> kGreek = {
    "alpha", "beta",  "gamma", "delta", "epsilon", "zeta",  "eta",     "theta", "iota",
    "kappa", "lambda", "mu",   "nu",    "xi",      "pi",    "rho",     "sigma", "tau",
    "upsilon", "phi", "chi",   "psi",   "omega",   "Gamma", "Delta",   "Theta", "Lambda",
    "Xi",    "Pi",    "Sigma", "Upsilon", "Phi",   "Psi",   "Omega",   "varphi"};

std::string base_tex(std::string_view s) {
  for (auto g : kGreek)
    if (s == g) return "\\" + std::string(s);
  if (s.size() == 1) return std::string(s);
  return "\\mathit{" + std::string(s) + "}";
}

std::string escape_sub(std::string_view s) {
  for (auto g : kGreek)
    if (s == g) return "\\" + std::string(s);
  std::string out;
  for (char c : s) {
    if (c == '_') out += "\\_";
    else out += c;
  }
  return out;
}
}  // namespace

std::string tex_name(const std::string& name) {
  // base_sub
  if (auto u = name.find('_'); u != std::string::npos && u > 0 && u + 1 < name.size())
    return base_tex(std::string_view(name).substr(0, u)) + "_{" +
           escape_sub(std::string_view(name).substr(u + 1)) + "}";
  // letters followed by digits (and maybe letters): x1, lambda3, x1s
  std::size_t k = 0;
  while (k < name.size() && std::isalpha(static_cast<unsigned char>(name[k]))) ++k;
  if (k > 0 && k < name.size() && std::isdigit(static_cast<unsigned char>(name[k])))
    return base_tex(std::string_view(name).substr(0, k)) + "_{" +
           escape_sub(std::string_view(name).substr(k)) + "}";
  return base_tex(name);
}

}  // namespace idapbc::expr
