// Invariants of a linear (affine) vector field X = A x + b read off the structure of A: no
// ansatz. The left Jordan chains of A (of the augmented [A b; 0 0] when b != 0) give linear
// forms l with X l_1 = lambda l_1, X l_k = lambda l_k + l_{k-1}; with one time function tau
// (X tau = 1: l_2/l_1 of a nilpotent chain, log(l_1)/lambda, or an angle) every block gives
// invariants (Olver, Applications of Lie Groups, sec. 2.1 (flows of linear fields); Sneddon
// ch. 2 for the characteristic system):
//   - nilpotent chains: l_1 and sum_i (-tau)^i/i! l_{k-i} times l_1^(k-2) (polynomial);
//   - real eigenvalues: ratios of powers l_1^Q m_1^(-P) for lambda_l/lambda_m = P/Q,
//     and within a chain the same polynomial combinations divided by l_1^(k-1);
//   - complex pairs (t^2 + p t + q): the radius q u^2 + p u v + v^2 and the angle.
// The structure is decided exactly (rational arithmetic over the parameters' field): when a
// decision (is this pivot zero? are these eigenvalues equal?) depends on a parameter's value,
// or an eigenvalue is neither rational nor part of a complex pair, nothing is returned and the
// other methods are used. What is returned is not yet verified (the collector does that).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/integrals/ansatz.hpp"

namespace idapbc::integrals {

struct LinearInvariant {
  GiNaC::ex value;
  std::string method;
};

// Candidate invariants of `op` when its coefficients are affine in x with coefficients free
// of x (numbers or parameters) and A's structure can be decided; nullopt otherwise.
std::optional<std::vector<LinearInvariant>> linear_invariants(const Operator& op, const std::vector<GiNaC::symbol>& x,
                                                              const Deadline& deadline);

}  // namespace idapbc::integrals
