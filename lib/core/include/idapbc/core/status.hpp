// Outcomes as types (SymEngine's typed "unsolved" results are the model): one
// Status for what a stage found, one Evidence for how a claim was verified, and
// the Stage that reached a time limit. Only the emitters turn them into text
// (idapbc/emit/names.hpp); the library compares enums, never strings.
#pragma once

namespace idapbc {

// What a solver stage found. `derived` is the PDE stage's result (nothing solved yet).
enum class Status { derived, solved, partial, incompatible, unsolved };

// How a claim was checked: `symbolic` (a normal form simplified to 0), `numeric`
// (zero at random points in high precision, for every parameter value),
// `numeric_at_values` (zero at the spec's parameter values only), `none` (not shown).
enum class Evidence { none, symbolic, numeric, numeric_at_values };

// The pipeline's stages after the spec is read, for "the time limit was reached in ...".
enum class Stage { none, kinetic, solve, controller, simulate };

// The weaker of two pieces of evidence (a chain of checks is as strong as its weakest).
constexpr Evidence weakest(Evidence a, Evidence b) { return a > b ? a : b; }

}  // namespace idapbc
