// A strict expression parser with source positions.
//
// GiNaC's own parser reports no positions, treats I/E/Pi specially, knows no
// user functions and will happily build x^(10^10); this one reads the
// spec's expression syntax (+ - * / ^, parentheses, sin cos tan exp log
// sqrt asin acos atan sinh cosh tanh abs, Pi, declared names and unknown
// functions), reports every error at its column, and refuses expressions
// beyond the limits before building them.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "idapbc/core/error.hpp"
#include "idapbc/expr/symbol_table.hpp"

namespace idapbc::expr {

struct ParseLimits {
  std::size_t max_length = 65536;  // characters in one expression
  int max_depth = 200;             // nesting of parentheses and operators
  int max_exponent = 100;          // |n| for numeric exponents
  std::size_t max_digits = 1000;   // digits in one number literal
  std::size_t max_value_digits = 2000;  // digits of a number it computes (1000 nines e1000)
  std::size_t max_nodes = 200000;  // size of the built expression tree
};

// Parses `text`; `where` is the position of its first character. `let`
// names are replaced by their expressions. Throws UserError.
GiNaC::ex parse(const std::string& text, const SymbolTable& table, const SourceLocation& where,
                const ParseLimits& limits = {});

// Throws UserError(expression_too_large / exponent_too_large) when `e`
// exceeds the limits; used after parsing and after substitutions.
void check_limits(const GiNaC::ex& e, const SourceLocation& where, const ParseLimits& limits = {});

}  // namespace idapbc::expr
