// An estimate of the region of attraction (internal to the control stage; see control.hpp).
//
// Wanted: the largest c such that the connected component Omega_c of {H_d < H_d(x*) + c}
// containing x* stays where the design is valid (M_d positive definite, no denominator,
// logarithm argument or base of a non-integer power crossing zero, the spec's `assume` on the
// states) and holds no other critical point of H_d. In Omega_c, H_d is a Lyapunov function of
// the closed loop, so trajectories starting there stay there (LaSalle).
//
// Sampled, not proved. Rays x(t) = x* + t S v from x*, S = diag(max(|x*_i|, 1)). The directions
// v: the 2n axes; then, mapped by the whitening W = L^-T of the Hessian of H_d at x* (scaled,
// floored at 1e-4 of its trace), so that they crowd into the soft directions (the valleys that
// lead to other minima), the whitened axes, diagonals (n <= 5) and Halton points of [-1, 1]^n:
// 192 in all (n = 1: 2). Then a compass search (steps 0.25 down to 0.01 in whitened coordinates,
// at most 48 rays) around the ray that set the limit, which approaches a saddle between rays.
//
// Along each ray, t on a geometric grid (ratio 1.12) from 1e-3 to the sampling radius 10, to the
// first bad point: a validity function with another sign than at x* or below 1% of its size
// there (so that u stays bounded, and the pole of a logarithm, where H_d grows only like log^2,
// is kept at a distance), M_d with a Cholesky pivot below 1% of its value at x*, a non-finite
// value, or dH_d/dt <= 0. That last rule makes the answer conservative: where H_d increases
// strictly along every ray up to a level, the part of the sublevel set reached along the rays is
// star-shaped, holds no critical point, and its boundary lies on the level set, so it is the
// component (a curved valley stops it early). The first bad point is found by bisection between
// grid points, and the ray's level is H_d there minus H_d(x*); reaching the radius counts as a
// limit ("sampling box"); a ray is left as soon as H_d exceeds the smallest level found so far
// (it cannot lower it). c is 0.9 times the smallest level over the rays: a margin for the
// directions between them. Between grid points nothing is checked, so a limit narrower than a
// grid step can be missed; a denominator that only touches zero (a double root) is seen only
// through H_d.
//
// The box is the extent of the points where each ray crosses the level c (by bisection, H_d
// being increasing there); the boundary point is that crossing on the ray that set the limit.
// The work is bounded by the number of evaluations (at most 240 rays x (82 grid points + 24
// bisection steps + 20 for the box)), never by time, so the answer is the same in every run:
// about 20 000 evaluations, 5-25 ms, on the shipped specs.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "idapbc/control/control.hpp"
#include "idapbc/core/deadline.hpp"
#include "idapbc/solution/solution.hpp"

namespace idapbc::control::detail {

struct RegionProblem {
  GiNaC::ex H_d;
  std::vector<GiNaC::ex> scanned;          // also searched for denominators, logs, roots (u, plant)
  std::optional<GiNaC::matrix> M_d;        // must stay positive definite (mechanical)
  std::vector<GiNaC::symbol> coordinates;  // of H_d: x, or q then p
  GiNaC::exmap point;                      // x*, every coordinate
  GiNaC::exmap parameters;                 // values substituted first
  std::vector<GiNaC::symbol> positive, nonzero;  // the spec's assume (states among them count)
};

struct RegionOptions {
  std::size_t rays = 192;
  std::size_t refinements = 48;  // rays of the compass search around the limiting one
  double radius = 10;            // in units of max(|x*_i|, 1)
  double first_step = 1e-3;
  double growth = 1.12;  // of the geometric grid along a ray
  double margin = 0.9;   // c = margin * the smallest level found
  double floor = 0.01;   // a validity function keeps this part of its size at x* (M_d: pivots)
  int bisections = 24;
};

// The estimate started: everything that takes computer algebra (the validity functions, the
// compiled program, the values at x*) done here, the sampling along the rays (plain floating
// point) on a second thread; PendingRegion waits for it when read. A time limit reached while
// sampling leaves the region not estimated.
PendingRegion start_region(const RegionProblem& p, const Deadline& deadline, const RegionOptions& o = {});

// The same, waited for.
Region estimate_region(const RegionProblem& p, const Deadline& deadline,
                       const RegionOptions& o = {});

// The problem for a chosen law of the control stage: H_d and u of `law`, the plant's H (PCH)
// or M^-1 (mechanical) scanned too, and M_d (the kinetic stage's, else the model's) for
// mechanical specs; a time limit reached here leaves the region not estimated.
PendingRegion start_region(const solution::Solution& s, const Law& law, const Equilibrium& e,
                           const Deadline& deadline);

}  // namespace idapbc::control::detail
