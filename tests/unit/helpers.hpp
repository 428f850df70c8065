// Helpers shared by the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "idapbc/core/error.hpp"
#include "idapbc/emit/names.hpp"
#include "idapbc/expr/algebra.hpp"
#include "idapbc/pipeline/pipeline.hpp"

namespace idapbc {
// Outcomes in failure messages by their names (found by GoogleTest through ADL).
inline void PrintTo(Status s, std::ostream* os) { *os << emit::name(s); }
inline void PrintTo(Evidence e, std::ostream* os) { *os << emit::name(e); }
}  // namespace idapbc

namespace idapbc::test {

inline spec::Spec read(const std::string& yaml) { return spec::read_spec({"t.yaml", yaml}); }

// The formatted error `f` throws, or "" if it does not throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.format();
  }
  return "";
}

// A symbol of the spec by name.
inline GiNaC::ex sym(const spec::Spec& s, const std::string& name) {
  return s.symbols.find(name)->value;
}

}  // namespace idapbc::test

#define EXPECT_EQUIV(a, b) EXPECT_TRUE(::idapbc::expr::equal((a), (b))) << (a) << "  vs  " << (b)
