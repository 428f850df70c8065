// The conditions on the design's constants for x* to be assignable, derived symbolically, and
// what they prove (internal to the control stage).
//
// The Hessian B restricted to the kernel of the invariants' Jacobian Jx (k x n, full rank) is
// positive definite iff the bordered matrix [[0, Jx], [Jx', B]], its coordinates ordered so that
// the first k columns of Jx are independent, has leading principal minors of order 2k+1, ...,
// k+n of sign (-1)^k (the bordered Hessian test). With M_d(q*) for mechanical systems, its
// leading minors must be positive; and grad E(x*) must lie in the span of Jx's rows.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "equilibrium.hpp"
#include "idapbc/control/control.hpp"

namespace idapbc::control::detail {

struct Analysis {
  std::vector<Condition> conditions;
  // A proof that no value of `keep` assigns x*, for people (empty: none found).
  std::string proof;
};

// The conditions in the symbols `keep`, the other parameters at their values (made exact).
// Empty when the expressions grow too large. `positive`: the spec's assume.positive.
Analysis analyse(const Shaping& s, const GiNaC::matrix* Md, const std::vector<GiNaC::symbol>& keep,
                 const std::vector<GiNaC::symbol>& positive, const Deadline& deadline);

}  // namespace idapbc::control::detail
