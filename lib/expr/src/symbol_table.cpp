// The symbol table: one GiNaC symbol per declared name.
//
// Unknown functions (lambda3(q2)) are registered with GiNaC at run time;
// GiNaC's function registry is process-wide, so registrations are cached
// per (name, arity) for the life of the process.
#include "idapbc/expr/symbol_table.hpp"
#include "idapbc/expr/builtins.hpp"

#include <array>
#include <cctype>
#include <string_view>

#include "idapbc/core/errors.hpp"
#include "idapbc/expr/tex_name.hpp"

namespace idapbc::expr {

namespace {
constexpr std::string_view kConstants[] = {"Pi", "diff"};  // diff(f, k)(x): a derivative (parse.cpp)

unsigned register_function(const std::string& name, unsigned arity) {
  static std::map<std::pair<std::string, unsigned>, unsigned> cache;
  auto key = std::make_pair(name, arity);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  GiNaC::function_options opts(name, arity);
  opts.latex_name(tex_name(name));
  unsigned serial = GiNaC::function::register_new(opts);
  cache.emplace(key, serial);
  return serial;
}
}  // namespace

std::string describe(NameKind kind) {
  switch (kind) {
    case NameKind::state: return "a state";
    case NameKind::momentum: return "a momentum";
    case NameKind::parameter: return "a parameter";
    case NameKind::variable: return "a variable";
    case NameKind::unknown: return "the unknown";
    case NameKind::let: return "a 'let' name";
    case NameKind::function: return "an unknown function";
    case NameKind::internal: return "an internal name";
  }
  return "a name";
}

bool is_builtin(const std::string& name) {
  if (is_builtin_function(name)) return true;
  for (auto c : kConstants)
    if (name == c) return true;
  return false;
}

bool is_identifier(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return name.size() <= 64;
}

void SymbolTable::claim(const std::string& name, const SourceLocation& where) {
  if (!is_identifier(name)) throw errors::bad_name(where, name);
  if (is_builtin(name)) throw errors::reserved_name(where, name);
  if (auto it = index_.find(name); it != index_.end()) {
    const NameEntry& first = order_[it->second].second;
    throw errors::duplicate_name(where, name, describe(first.kind), first.where);
  }
}

GiNaC::symbol SymbolTable::declare_symbol(const std::string& name, NameKind kind,
                                          const SourceLocation& where) {
  claim(name, where);
  GiNaC::symbol s(name, tex_name(name));
  index_[name] = order_.size();
  order_.push_back({name, NameEntry{kind, s, 0, 0, where}});
  return s;
}

void SymbolTable::declare_let(const std::string& name, const GiNaC::ex& value,
                              const SourceLocation& where) {
  claim(name, where);
  index_[name] = order_.size();
  order_.push_back({name, NameEntry{NameKind::let, value, 0, 0, where}});
}

void SymbolTable::declare_function(const std::string& name, unsigned arity,
                                   const SourceLocation& where) {
  claim(name, where);
  unsigned serial = register_function(name, arity);
  index_[name] = order_.size();
  order_.push_back({name, NameEntry{NameKind::function, GiNaC::ex(), serial, arity, where}});
}

GiNaC::symbol SymbolTable::internal_symbol(const std::string& preferred) {
  if (const NameEntry* e = find(preferred); e && e->kind == NameKind::internal)
    return GiNaC::ex_to<GiNaC::symbol>(e->value);  // the same internal name, the same symbol
  std::string name = preferred;
  for (int k = 1; index_.count(name); ++k) name = preferred + "_" + std::to_string(k);
  GiNaC::symbol s(name, tex_name(name));
  index_[name] = order_.size();
  order_.push_back({name, NameEntry{NameKind::internal, s, 0, 0, {}}});
  return s;
}

const NameEntry* SymbolTable::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &order_[it->second].second;
}

std::vector<std::string> SymbolTable::names() const {
  std::vector<std::string> out;
  for (const auto& [n, e] : order_)
    if (e.kind != NameKind::internal) out.push_back(n);
  for (auto b : kBuiltinFunctions) out.emplace_back(b);
  for (auto c : kConstants) out.emplace_back(c);
  return out;
}

}  // namespace idapbc::expr
