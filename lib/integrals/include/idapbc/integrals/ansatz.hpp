// Undetermined coefficients: solutions of X_a u = f_a (a = 1..m) of the
// form u = sum_k c_k b_k, the b_k monomials of bounded total degree in the
// equation's own atoms: the variables, sin/cos of the angles present
// (trigonometric sums expanded, sin^2 = 1 - cos^2), and the exp, log and
// sqrt terms present. The conditions are linear in the c_k over the field
// of the parameters. Sufficient, not necessary: whatever is returned
// solves the equations; what is not found is simply not returned.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "idapbc/core/deadline.hpp"

namespace idapbc::integrals {

struct Operator {
  std::vector<GiNaC::ex> coefficients;  // X = sum_i coefficients[i] d/dx_i
};

// Linearly independent nonconstant polynomial invariants (X_a u = 0 for all
// a) of total degree <= degree, lowest degree first.
std::vector<GiNaC::ex> ansatz_invariants(const std::vector<Operator>& ops,
                                         const std::vector<GiNaC::symbol>& x, int degree,
                                         const Deadline& deadline);

// A solution of X_a u = f_a for all a of total degree <= degree, if one
// exists. Without `angles_polynomial`, variables that occur only inside
// sin/cos/tan enter through their sines and cosines alone (a smaller basis).
// `extra_atoms` (such as log(f) for the factors f of the coefficients) join
// the equation's own atoms; `reciprocals` F (polynomials in x) give generators 1/F, for
// rational solutions such as x1 + x1/x3.
std::optional<GiNaC::ex> ansatz_particular(const std::vector<Operator>& ops,
                                           const std::vector<GiNaC::ex>& rhs,
                                           const std::vector<GiNaC::symbol>& x, int degree,
                                           const Deadline& deadline, bool angles_polynomial = true,
                                           const std::vector<GiNaC::ex>& extra_atoms = {},
                                           const std::vector<GiNaC::ex>& reciprocals = {});

// The irreducible factors (depending on x) of the denominators of f_a / P_ai, those in the most
// denominators first, at most `limit`: candidate reciprocals for a rational particular solution.
std::vector<GiNaC::ex> denominator_factors(const std::vector<Operator>& ops, const std::vector<GiNaC::ex>& rhs,
                                           const std::vector<GiNaC::symbol>& x, std::size_t limit = 2);

// Candidate logarithmic atoms for a particular solution: log(f) for the
// irreducible factors f (depending on x) of the denominators of f_a / P_ai,
// the integrands of the characteristic system, at most `limit` of them.
std::vector<GiNaC::ex> log_atoms(const std::vector<Operator>& ops, const std::vector<GiNaC::ex>& rhs,
                                 const std::vector<GiNaC::symbol>& x, std::size_t limit = 3);

}  // namespace idapbc::integrals
