// Darboux polynomials of a family of vector fields X_a: polynomials F with X_a F = lambda_a F
// for every a (the cofactors lambda_a polynomial, or rational with denominators free of F).
// Products of their powers with sum_k m_k lambda_{k,a} = 0 are common invariants, and sums
// of their logarithms with sum_k c_k lambda_{k,a} = f_a are particular solutions: both
// conditions are linear in m (resp. c) over the field of the parameters (Darboux 1878;
// the method behind Prelle-Singer). The cross-ratio of four points is such a product for the
// projective group of the line.
//
// Candidates are the irreducible factors (GiNaC's factor) of the coefficients, of the 2x2
// minors of the fields' coefficients (for families), and the differences x_i - x_j; only those
// that are Darboux for every field are kept. Every result is checked by the caller.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/integrals/ansatz.hpp"

namespace idapbc::integrals {

struct DarbouxPolynomial {
  GiNaC::ex F;
  std::vector<GiNaC::ex> cofactors;  // X_a F / F
};

std::vector<DarbouxPolynomial> darboux_polynomials(const std::vector<Operator>& ops,
                                                   const std::vector<GiNaC::symbol>& x,
                                                   const Deadline& deadline);

// prod F_k^m_k for a basis of the exponents m with sum_k m_k lambda_{k,a} = 0 (integers when
// the exponents are rational), each depending on x.
std::vector<GiNaC::ex> darboux_invariants(const std::vector<DarbouxPolynomial>& ds,
                                          const std::vector<GiNaC::symbol>& x);

// sum_k c_k log F_k with sum_k c_k lambda_{k,a} = f_a for every a, if such c exist.
std::optional<GiNaC::ex> darboux_particular(const std::vector<DarbouxPolynomial>& ds,
                                            const std::vector<GiNaC::ex>& rhs,
                                            const std::vector<GiNaC::symbol>& x);

}  // namespace idapbc::integrals
