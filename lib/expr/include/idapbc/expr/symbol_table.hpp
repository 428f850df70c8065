// The one symbol table of a spec: the only maker of GiNaC symbols.
//
// GiNaC tells symbols apart by a hidden serial, not by name, so every
// expression of a spec must be built from the symbols handed out here.
// Names are unique across kinds (a state cannot also be a parameter).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/error.hpp"

namespace idapbc::expr {

enum class NameKind { state, momentum, parameter, variable, unknown, let, function, internal };

// "a state", "a parameter", ... for messages.
std::string describe(NameKind kind);

struct NameEntry {
  NameKind kind;
  GiNaC::ex value;        // the symbol, or a let's expression
  unsigned serial = 0;    // unknown functions: GiNaC function serial
  unsigned arity = 0;     // unknown functions: number of arguments
  SourceLocation where;   // where it was declared
};

class SymbolTable {
 public:
  // Declares a symbol; throws UserError if the name is taken or reserved.
  GiNaC::symbol declare_symbol(const std::string& name, NameKind kind, const SourceLocation& where);
  // Declares a `let` abbreviation for an already parsed expression.
  void declare_let(const std::string& name, const GiNaC::ex& value, const SourceLocation& where);
  // Declares an unknown function of `arity` arguments, e.g. lambda3(q2).
  void declare_function(const std::string& name, unsigned arity, const SourceLocation& where);
  // A symbol for internal use (the unknown H_a, ...), renamed if the name is taken.
  GiNaC::symbol internal_symbol(const std::string& preferred);

  const NameEntry* find(const std::string& name) const;
  // Every declared name plus the built-ins, for "did you mean".
  std::vector<std::string> names() const;
  // Every declared name with its entry, in declaration order.
  const std::vector<std::pair<std::string, NameEntry>>& entries() const { return order_; }

 private:
  void claim(const std::string& name, const SourceLocation& where);
  std::map<std::string, std::size_t> index_;
  std::vector<std::pair<std::string, NameEntry>> order_;
};

// True for names of built-in functions and constants (sin, Pi, ...).
bool is_builtin(const std::string& name);
// True for valid identifiers: [A-Za-z][A-Za-z0-9_]*.
bool is_identifier(const std::string& name);

}  // namespace idapbc::expr
