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

// A normal form of e (numerator over denominator without a common factor, as GiNaC::normal;
// constant factors and the factored parts may be placed otherwise) through a smaller
// expression, when e is weighted-homogeneous; nullopt when it is not (or holds a radical).
//
// Symbols and the atoms of e (what is not a sum, a product, an integer power or a number: sin q,
// an unknown's call) are its variables. When every sum in e weighs the same in each of its terms
// under a weight vector w with w_v = 1 for a symbol v not inside an atom (w found from those
// equations), e is homogeneous: e(x) = v^d e(v = 1)(x_i v^(-w_i)), d the weight of e. The normal
// form of e(v = 1), in one variable fewer (recursively), is made homogeneous again factor by
// factor, each by the powers of v whose lowest exponent is zero, times v^(d - its weight):
// minimal homogenizations of coprime polynomials are coprime, and none is divisible by v.
// GiNaC's gcd slows steeply with the number of variables and the degrees, and the matching
// equations of a mechanical system are homogeneous in its physical parameters (their units).
// The smaller expression is normalized by reduced_fraction(., min_size).
std::optional<GiNaC::ex> normal_weighted(const GiNaC::ex& e, std::size_t min_size = 0);

// e as one reduced fraction: normal_weighted from min_size tree nodes on, else (and when it
// finds nothing to take out) GiNaC::normal. Below that size GiNaC's normal is fast and the
// weighing would cost as much.
GiNaC::ex reduced_fraction(const GiNaC::ex& e, std::size_t min_size = 700);

// GiNaC::divide(a, y, q) for a polynomial a with rational coefficients and a symbol y: the same
// answer and the same q, which is not expanded (GiNaC's recursive long division in the first
// symbol of a: the quotients of the coefficients of its powers, times those powers), so that
// what is printed of it is too. Each level's coefficients are found in one pass over the terms
// (GiNaC finds one per degree, and subtracts it), and a product or a power fails at once when y,
// a prime, divides none of its factors. False for anything else.
bool divide_by_symbol(const GiNaC::ex& a, const GiNaC::symbol& y, GiNaC::ex& q);

// False only when b certainly does not divide a, both polynomials with rational coefficients in
// symbols (true, "may divide", for anything else): their images in F_p[x], the other symbols at
// fixed values modulo the prime p = 2^31 - 1, x a symbol of b, are divided. If b divided a, the
// image of b would divide that of a whenever the leading coefficient of b in x and the
// denominators survive (Gauss's lemma: the quotient of the primitive parts is integral). A
// failing exact division (GiNaC's divide) takes long divisions of whole polynomials; this
// takes one pass over the terms.
bool may_divide(const GiNaC::ex& a, const GiNaC::ex& b);

}  // namespace idapbc::expr
