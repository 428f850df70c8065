// The built-in functions of the spec language, in one list (an X-macro) that the parser, the
// printer, the compiled evaluator, the symbol table and the algebra helpers all expand, so that
// adding a function is one line here (and its evaluation in compile.cpp).
//
// IDAPBC_BUILTIN_FUNCTIONS(X) calls X(name) for each; `name` is also the GiNaC function
// (GiNaC::sin, ...). GiNaC writes sqrt(x) as a power, never as a function object.
#pragma once

#include <algorithm>
#include <iterator>
#include <string_view>

#define IDAPBC_BUILTIN_FUNCTIONS(X) \
  X(sin) X(cos) X(tan) X(exp) X(log) X(sqrt) X(asin) X(acos) X(atan) X(sinh) X(cosh) X(tanh) X(abs)

namespace idapbc::expr {

#define IDAPBC_BUILTIN_NAME(n) #n,
inline constexpr std::string_view kBuiltinFunctions[] = {IDAPBC_BUILTIN_FUNCTIONS(IDAPBC_BUILTIN_NAME)};
#undef IDAPBC_BUILTIN_NAME

// True for the name of a built-in function.
inline bool is_builtin_function(std::string_view name) {
  return std::find(std::begin(kBuiltinFunctions), std::end(kBuiltinFunctions), name) != std::end(kBuiltinFunctions);
}

}  // namespace idapbc::expr
