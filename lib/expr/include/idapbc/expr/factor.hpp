// Factorization of polynomials with their weighted homogeneities taken out first.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace idapbc::expr {

// The same factorization over the rationals as GiNaC::factor (the factors may differ from
// GiNaC's by constant multiples), cheaper when p is weighted-homogeneous.
//
// p is weighted-homogeneous in its symbols x_1..x_n under a weight vector w when every term
// x^a has the same weight w . a. The factors of such a polynomial are weighted-homogeneous too
// (the ring is graded by Z^r, and the product of the highest and of the lowest components of
// two factors is that of their product). So for each of the r independent weight vectors one
// symbol can be set to 1, the smaller polynomial factored, and each of its factors made
// homogeneous again by the unique powers of the symbols set to 1 whose lowest exponent is
// zero. A mechanical system's polynomials are typically homogeneous in its physical
// parameters and in sines and cosines (weights of length, mass, degree), and GiNaC's
// multivariate factorization slows steeply with the number of variables and the degrees.
//
// The product of the factors is checked against p (expanded); anything not a polynomial with
// rational coefficients in symbols, and any failed check, goes to GiNaC::factor as it is.
GiNaC::ex factor(const GiNaC::ex& p);

// The factorization through the smaller polynomial (its monomial content and weighted
// homogeneities taken out); nullopt when there is nothing to take out, p is not such a
// polynomial, or the check fails.
std::optional<GiNaC::ex> factor_weighted(const GiNaC::ex& p);

}  // namespace idapbc::expr
