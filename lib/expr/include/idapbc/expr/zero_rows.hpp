// Zero tests of many expressions at once (the rows of a residual), with the evidence of
// algebra.hpp's zero_evidence and less work. Implemented in algebra.cpp next to it.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <optional>
#include <vector>

#include "idapbc/core/status.hpp"

namespace idapbc::expr {

// True if the normal form of `e` (after rewriting tan and sin^2, as zero_evidence does) is 0.
bool symbolically_zero(const GiNaC::ex& e);

// For each row the evidence that it is identically zero, of the kind and strength that
// zero_evidence (rows of fewer than `symbolic_nodes` nodes) or numerically_zero (larger rows)
// gives, with less work: every row at one random point first (a row clearly nonzero there,
// |value| > 1e-20, is rejected before any normal form; with `all_needed` one such row ends
// the test), the normal form only for the small rows, and the numeric test (20 random points
// in 50-digit arithmetic, |value| <= 1e-35) only for the rows still open, on the rows
// compiled once with their common subexpressions shared. Rows that cannot be evaluated so
// (too many poles together) are tested alone. `check` runs between steps (a deadline).
std::vector<std::optional<Evidence>> rows_zero_evidence(const std::vector<GiNaC::ex>& rows, std::size_t symbolic_nodes,
                                                        bool all_needed, const std::function<void()>& check = {});

}  // namespace idapbc::expr
