// The search for design constants (design.tune) that make x* a strict minimum of H_d, as
// well conditioned as the box allows (internal to the control stage).
//
// Deterministic: a grid over the box (plus the spec's written values), then a compass search
// from the best few grid points, then each value rounded to the fewest significant digits that
// keep at least 90% of the margin reached (so the values print short, and the certificate that
// follows can be exact in rational arithmetic). The chosen values are certified afterwards by
// the same checks as any spec's (choose_phi, check_minimum, the closed loop), never by the
// search's own numbers.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "landscape.hpp"

namespace idapbc::control::detail {

struct Range {
  GiNaC::symbol symbol;
  double lo = 0, hi = 0;
  std::optional<double> start;  // the spec's value, if in the box
};

struct Search {
  bool found = false;
  std::vector<GiNaC::numeric> values;  // rounded, in the box (when found)
  double margin = 0;                   // at `values`
  std::size_t evaluations = 0;
  std::size_t grid = 0;                // points of the global stage
  // The best point seen when none is feasible (for the report): its margin and whether the
  // gradient condition held there.
  std::optional<std::vector<double>> best;
  double best_margin = 0;
  bool best_gradient = false;
};

Search search(const Landscape& l, const std::vector<Range>& box, const Deadline& deadline);

}  // namespace idapbc::control::detail
