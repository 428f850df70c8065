// Common subexpressions: a list of expressions as straight-line code.
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace idapbc::expr {

// Temporaries in evaluation order (each uses only earlier ones), then the
// outputs in terms of them. A subexpression is shared when it occurs at
// least twice (products of a number and a symbol excepted).
struct Program {
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> temporaries;
  std::vector<GiNaC::ex> outputs;
};

// Temporaries are named t1, t2, ... skipping the names in `taken`.
Program common_subexpressions(const std::vector<GiNaC::ex>& outputs, const std::set<std::string>& taken = {});

}  // namespace idapbc::expr
