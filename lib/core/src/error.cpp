// Error formatting and the wording of every user error.
#include <fmt/format.h>

#include "idapbc/core/error.hpp"
#include "idapbc/core/errors.hpp"

namespace idapbc {

namespace {
std::string position(const SourceLocation& w) {
  if (w.line > 0) return fmt::format("{}:{}:{}", w.file, w.line, w.column);
  return w.file;
}

// A diagnostic is one line: control characters from the spec (a key or name
// spanning lines in YAML) are shown escaped, as in "a\nb".
std::string one_line(std::string s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
    else out += c;
  }
  return out;
}
}  // namespace

UserError::UserError(std::string id, SourceLocation where, std::string message, std::string hint)
    : std::runtime_error(message),
      id_(std::move(id)),
      where_(std::move(where)),
      message_(std::move(message)),
      hint_(std::move(hint)) {}

std::string UserError::format() const {
  std::string out = fmt::format("{}: error[{}]: {}", position(where_), id_, message_);
  if (!where_.path.empty()) out += fmt::format(" (at {})", where_.path);
  if (!hint_.empty()) out += "; " + hint_;
  return one_line(std::move(out));
}

InternalError::InternalError(const std::string& what, const char* file, int line)
    : std::logic_error(fmt::format("internal error: {} ({}:{})", what, file, line)) {}

std::string Warning::format() const {
  std::string out = fmt::format("{}: warning[{}]: {}", position(where), id, message);
  if (!where.path.empty()) out += fmt::format(" (at {})", where.path);
  return one_line(std::move(out));
}

namespace errors {

namespace {
std::string did_you_mean(std::string_view s) {
  return s.empty() ? std::string() : fmt::format("did you mean '{}'?", s);
}
}  // namespace

UserError cannot_read(const Loc& l, std::string_view reason) {
  return {"io", l, fmt::format("cannot read the spec: {}", reason)};
}
UserError input_too_large(const Loc& l, std::size_t bytes, std::size_t limit) {
  return {"input_too_large", l,
          fmt::format("the spec is {} bytes; the limit is {} bytes", bytes, limit)};
}
UserError expanded_too_large(const Loc& l, std::size_t limit) {
  return {"input_too_large", l,
          fmt::format("the expressions of the spec, with YAML aliases expanded, are longer than "
                      "{} characters",
                      limit)};
}
UserError empty_spec(const Loc& l) { return {"empty_spec", l, "the spec is empty"}; }
UserError syntax(const Loc& l, std::string_view what) {
  return {"syntax", l, fmt::format("invalid YAML/JSON: {}", what)};
}
UserError json_syntax(const Loc& l, std::string_view what) {
  return {"syntax", l, fmt::format("invalid JSON (a .json file is read as strict JSON): {}", what)};
}
UserError yaml_tab(const Loc& l) {
  return {"syntax", l, "a tab in the indentation: YAML indents with spaces only; replace the tab with spaces"};
}
UserError nesting_too_deep(const Loc& l, int limit) {
  return {"nesting_too_deep", l, fmt::format("the document nests deeper than {} levels", limit)};
}
UserError wrong_type(const Loc& l, std::string_view key, std::string_view expected,
                     std::string_view got) {
  // A key name is quoted; a description ("the spec", "an equation") is not.
  bool name = key.find(' ') == std::string_view::npos;
  std::string what = name ? fmt::format("'{}'", key) : std::string(key);
  return {"wrong_type", l, fmt::format("{} must be {}, not {}", what, expected, got)};
}
UserError missing_key(const Loc& l, std::string_view key) {
  return {"missing_key", l, fmt::format("missing required key '{}'", key)};
}
UserError unknown_key(const Loc& l, std::string_view key, std::string_view suggestion) {
  return {"unknown_key", l, fmt::format("unknown key '{}'", key), did_you_mean(suggestion)};
}
UserError duplicate_key(const Loc& l, std::string_view key, int first_line) {
  return {"duplicate_key", l,
          fmt::format("duplicate key '{}' (first given on line {})", key, first_line)};
}
UserError not_a_state(const Loc& l, std::string_view name, std::string_view is_what) {
  return {"unknown_key", l,
          fmt::format("'{}' is {}, not a state; the equilibrium gives a value for each state", name,
                      is_what)};
}
UserError key_not_allowed(const Loc& l, std::string_view key, std::string_view kind) {
  return {"key_not_allowed", l, fmt::format("key '{}' does not apply to a {} spec", key, kind)};
}
UserError missing_kind(const Loc& l) {
  return {"missing_kind", l,
          "the spec must give one problem: 'states' (port-Hamiltonian), 'mechanical' or 'pde'"};
}
UserError conflicting_kind(const Loc& l, std::string_view first, std::string_view second) {
  return {"conflicting_kind", l,
          fmt::format("'{}' and '{}' give two problems; a spec has exactly one", first, second)};
}
UserError bad_value(const Loc& l, std::string_view what) { return {"bad_value", l, std::string(what)}; }
UserError conflicting_design(const Loc& l, std::string_view first, std::string_view second) {
  return {"conflicting_kind", l,
          fmt::format("'{}' and '{}' both state the design; give only one", first, second)};
}
UserError bad_name(const Loc& l, std::string_view name) {
  return {"bad_name", l,
          fmt::format("'{}' is not a valid name (letters, digits and '_', starting with a letter)",
                      name)};
}
UserError reserved_name(const Loc& l, std::string_view name) {
  return {"reserved_name", l,
          fmt::format("'{}' is a built-in function or constant and cannot be declared", name)};
}
UserError duplicate_name(const Loc& l, std::string_view name, std::string_view as_what,
                         const Loc& first) {
  return {"duplicate_name", l,
          fmt::format("'{}' is already declared as {} (line {})", name, as_what, first.line)};
}
UserError parameter_not_numeric(const Loc& l, std::string_view name) {
  return {"parameter_not_numeric", l,
          fmt::format("the value of parameter '{}' must be a real number or null", name)};
}
UserError expr_syntax(const Loc& l, std::string_view what) {
  return {"expression_syntax", l, std::string(what)};
}
UserError unknown_symbol(const Loc& l, std::string_view name, std::string_view suggestion) {
  return {"unknown_symbol", l, fmt::format("'{}' is not declared", name), did_you_mean(suggestion)};
}
UserError unknown_function(const Loc& l, std::string_view name, std::string_view suggestion) {
  return {"unknown_function", l, fmt::format("unknown function '{}'", name),
          did_you_mean(suggestion)};
}
UserError not_a_function(const Loc& l, std::string_view name) {
  return {"not_a_function", l, fmt::format("'{}' is not a function", name)};
}
UserError missing_arguments(const Loc& l, std::string_view name) {
  return {"missing_arguments", l,
          fmt::format("function '{}' must be called with its arguments", name)};
}
UserError arity(const Loc& l, std::string_view name, unsigned expected, unsigned got) {
  return {"arity", l,
          fmt::format("'{}' takes {} argument{}, got {}", name, expected, expected == 1 ? "" : "s",
                      got)};
}
UserError division_by_zero(const Loc& l) { return {"division_by_zero", l, "division by zero"}; }
UserError undefined_value(const Loc& l, std::string_view what) {
  return {"undefined_value", l, fmt::format("{} is undefined", what)};
}
UserError exponent_too_large(const Loc& l, std::string_view exponent, int limit) {
  return {"exponent_too_large", l,
          fmt::format("the exponent {} is larger than the limit {}", exponent, limit)};
}
UserError expression_too_deep(const Loc& l, int limit) {
  return {"expression_too_deep", l,
          fmt::format("the expression nests deeper than {} levels", limit)};
}
UserError expression_too_large(const Loc& l, std::size_t limit) {
  return {"expression_too_large", l,
          fmt::format("the expression has more than {} terms and factors", limit)};
}
UserError expression_too_long(const Loc& l, std::size_t limit) {
  return {"expression_too_large", l,
          fmt::format("the expression is longer than {} characters", limit)};
}
UserError number_too_long(const Loc& l, std::size_t limit) {
  return {"number_too_long", l, fmt::format("a number has more than {} digits", limit)};
}
UserError matrix_shape(const Loc& l, std::string_view what) {
  return {"matrix_shape", l, std::string(what)};
}
UserError not_skew(const Loc& l, std::string_view m, int i, int j, std::string_view sum) {
  return {"not_skew_symmetric", l,
          fmt::format("'{}' must be skew-symmetric, but {}[{},{}] + {}[{},{}] = {}", m, m, i, j,
                      m, j, i, sum)};
}
UserError not_symmetric(const Loc& l, std::string_view m, int i, int j, std::string_view diff,
                        std::string_view shown) {
  return {"not_symmetric", l,
          fmt::format("'{}' must be symmetric, but {}[{},{}] - {}[{},{}] = {}",
                      shown.empty() ? m : shown, m, i, j, m, j, i, diff)};
}
UserError not_psd(const Loc& l, std::string_view m, std::string_view where,
                  std::string_view detail) {
  return {"not_positive_semidefinite", l,
          fmt::format("'{}' must be positive semidefinite, but {} {}", m, where, detail)};
}
UserError rank_deficient(const Loc& l, std::string_view m, unsigned expected, unsigned got) {
  return {"rank_deficient", l,
          fmt::format("'{}' must have full column rank {}, but its rank is {}", m, expected, got)};
}
UserError singular(const Loc& l, std::string_view m) {
  return {"singular_matrix", l, fmt::format("'{}' is singular (its determinant is 0)", m)};
}
UserError state_dependent(const Loc& l, std::string_view what) {
  return {"state_dependent", l, std::string(what)};
}

UserError phi_arguments(const Loc& l, std::string_view names, std::string_view allowed) {
  return {"phi_arguments", l,
          fmt::format("'Phi' must be a function of the invariants only, but it uses {}", names),
          fmt::format("write it in {} and the parameters", allowed)};
}

UserError no_value(const Loc& l, std::string_view parameter) {
  return {"no_value", l, fmt::format("parameter '{}' has no value; the simulation needs one", parameter),
          "give it a number under 'parameters'"};
}

}  // namespace errors
}  // namespace idapbc
