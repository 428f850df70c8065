// First integrals (invariants) of a family of vector fields X_1..X_m: the
// functions phi with X_a phi = 0 for every a. Methods, cheapest first
// (METHOD.md; Sneddon ch. 2):
//   1. variables with zero coefficient in every X_a;
//   2. closed pairs: P_j/P_i depending only on x_i, x_j (and variables
//      constant along X_a): the ODE dx_j/dx_i = P_j/P_i (ode.hpp);
//   3. reduction to constant coefficients: with a complete set psi of one
//      X_a, if every X_b psi_k is constant, the invariants of the others
//      are the linear combinations in the null space;
//   4. undetermined coefficients (ansatz.hpp), degree raised step by step, then
//      differences of time functions (time_functions.hpp: angles of rotations),
//      products of powers of Darboux polynomials (darboux.hpp);
//   5. multiplier combinations: exact or integrable Pfaffian forms (multipliers.hpp).
// Only functionally independent ones are kept (Jacobian rank at random points).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/integrals/ansatz.hpp"

namespace idapbc::integrals {

struct Invariant {
  GiNaC::ex value;
  std::string method;
  // The Pfaffian combination sum lambda_i dx_i that produced it.
  std::vector<GiNaC::ex> multipliers;
};

// The time limit reached inside first_integrals: a Timeout (caught as one) that carries the
// invariants found before it, each a common invariant independent of the others.
struct InvariantsTimedOut : Timeout {
  std::vector<Invariant> found;
};

// Up to `wanted` functionally independent common invariants. At the time limit it throws
// InvariantsTimedOut with those found so far.
// `values`: the parameters' values, where the choice of a method depends on a sign.
std::vector<Invariant> first_integrals(const std::vector<Operator>& ops,
                                       const std::vector<GiNaC::symbol>& x, std::size_t wanted,
                                       const Deadline& deadline, const GiNaC::exmap& values = {});

// Rank of the Jacobian of `fs` with respect to `x` at random points. With a deadline, it is
// checked before each entry is evaluated (a large invariant's entry can take long).
std::size_t jacobian_rank(const std::vector<GiNaC::ex>& fs, const std::vector<GiNaC::symbol>& x,
                          const Deadline* deadline = nullptr);

// Rank of a family of vector fields (rows) at random points.
std::size_t field_rank(const std::vector<Operator>& ops, const std::vector<GiNaC::symbol>& x);

// X phi.
GiNaC::ex apply(const Operator& op, const GiNaC::ex& phi, const std::vector<GiNaC::symbol>& x);

}  // namespace idapbc::integrals
