// The words for the typed outcomes (idapbc/core/status.hpp), the one place
// where they become text: the JSON, text, LaTeX and code emitters and the
// batch summary all print these strings (SPEC.md: "status", "verified_by").
#pragma once

#include <string_view>

#include "idapbc/core/status.hpp"

namespace idapbc::control {
enum class RegionLimit;  // control.hpp
}  // namespace idapbc::control
namespace idapbc::simulate {
enum class Start;  // simulate.hpp
}  // namespace idapbc::simulate

namespace idapbc::emit {

// "derived", "solved", "partial", "incompatible", "unsolved".
std::string_view name(Status s);

// "none", "symbolic", "numeric", "numeric at the parameter values".
std::string_view name(Evidence e);

// "none", "kinetic-energy matching", "solution", "controller", "simulation" (JSON
// time_limit_reached, and "the time limit was reached in the ... stage").
std::string_view name(Stage s);

// What limited the region-of-attraction estimate: "sampling box", "another critical point",
// "H_d not increasing along a ray", "M_d nearly singular", "denominator near zero",
// "logarithm argument near zero", "root argument near zero", "assume", "H_d not finite"
// ("near": below 1% of the value at x*).
std::string_view name(control::RegionLimit l);

// Where a simulation started: "perturbation", "x0", "region_boundary" (JSON simulation.start).
std::string_view name(simulate::Start s);

}  // namespace idapbc::emit
