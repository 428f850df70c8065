// Algebra helpers shared by the stages: simplification, zero tests,
// numeric evaluation at random points, cleaning of equation rows.
//
// Zero testing follows METHOD.md: a rational normal form first; when that
// is inconclusive (trig or radical identities), evaluation at random points
// in 40-digit arithmetic.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "idapbc/core/status.hpp"

namespace idapbc::expr {

// Rational normal form.
GiNaC::ex simplify(const GiNaC::ex& e);

// True if `e` is identically zero (symbolically, or numerically at random
// points when the normal form is inconclusive).
bool vanishes(const GiNaC::ex& e);
inline bool equal(const GiNaC::ex& a, const GiNaC::ex& b) { return vanishes(a - b); }

// How `e` was shown to be identically zero: symbolic (normal form after
// rewriting tan and sin^2), numeric (zero at 20 random points in 50-digit
// arithmetic), or nothing when it is not zero.
std::optional<Evidence> zero_evidence(const GiNaC::ex& e);

// exp(arg) with exp(a + c log g) = exp(a) g^c for numeric c, so that
// integrating factors stay algebraic.
GiNaC::ex exp_of(const GiNaC::ex& arg);

// Every exp(a + c log g) in `e` as exp(a) g^c, also for symbolic c (the principal power),
// then powers of one symbol merged (merge_powers): x^2 exp(-n log x) = x^(2 - n). Kept
// local (quadrature, integrating factors): symbolic powers are harder on GiNaC's gcd.
GiNaC::ex exp_to_power(const GiNaC::ex& e);

// Products and integer powers of exponentials merged: exp(a)*exp(b)^k = exp(a + k b).
GiNaC::ex merge_exp(const GiNaC::ex& e);

// Powers of the same symbol in products merged, x^a x^b = x^(a + b), and
// (x^a)^k = x^(a k) for integer k (principal powers): symbolic exponents
// that cancel then leave the normal form.
GiNaC::ex merge_powers(const GiNaC::ex& e);

// (p a)^k = p^k a^k for the factors p of a power's base that are positive (positive
// numbers, the `positive` symbols and their real powers), k not an integer: valid for
// the principal power since log(p a) = log p + log a when p > 0. Radicals of one energy
// then share their atoms: sqrt(x/A) and sqrt(A/x) x become A^(-1/2) x^(1/2), A^(1/2) x^(1/2).
GiNaC::ex split_positive_powers(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& positive);

// The nonzero coefficients of the numerator of e, expanded, as a polynomial in `vars` (the
// coefficients are whatever is free of vars): e vanishes identically iff all of them do.
std::vector<GiNaC::ex> coefficients_in(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars);

// The pieces of e that vanish iff e does, when e is a polynomial of total degree at most
// `max_degree` in `vars` (by its structure, unexpanded): e and its partial derivatives up to
// that order, each at vars = 0 (the Taylor coefficients). Each is free of vars and smaller
// than e, so cheaper to bring to a normal form. nullopt when e is not such a polynomial.
std::optional<std::vector<GiNaC::ex>> taylor_pieces(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                                                    int max_degree);

// The values t0 of the symbol t (rational in the parameters) for which the polynomial
// identity e(t0) = 0 holds in the variables `vars`: the roots of the linear factors of the gcd
// of e's coefficients (as a polynomial in vars). Empty when none is found.
std::vector<GiNaC::ex> identity_roots(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                                      const GiNaC::symbol& t);

// Zero at 20 random points in 50-digit arithmetic (no symbolic attempt):
// for expressions too large for a normal form.
bool numerically_zero(const GiNaC::ex& e);

// Number of nodes of the expression tree, counted up to `cap`.
std::size_t tree_size(const GiNaC::ex& e, std::size_t cap = 1000000);

// True if `e` contains any of `symbols`.
bool depends_on(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& symbols);

// The value of `e` at the given point (symbols and unknown function calls
// not in `point` stay symbolic), evaluated to a floating number if possible.
std::optional<double> evaluate(const GiNaC::ex& e, const GiNaC::exmap& point);

// Clears the denominators and the common polynomial factor of a row of
// expressions (an equation's coefficients and right side), and fixes the
// sign so that the first nonzero entry does not start with a minus.
void clean_row(std::vector<GiNaC::ex>& row);

// True if `e` is printed with a leading minus (a negative number, a product
// with a negative factor, or a sum of such terms).
bool sign_is_negative(const GiNaC::ex& e);

// The rank of a matrix of expressions.
unsigned rank(const GiNaC::matrix& m);

// sin/cos/tan of sums of variables and of small integer multiples (|n| <= 4)
// expanded into polynomials in sin/cos of the single variables; tan = sin/cos.
GiNaC::ex expand_trig(const GiNaC::ex& e);

// sin^2 = 1 - cos^2 applied to every power >= 2 of a sine (cos^2 = 1 - sin^2 when !to_cos), by
// GiNaC's algebraic substitution: sin(a)^5 becomes sin(a) (1 - cos(a)^2)^2.
GiNaC::ex pythagorean(const GiNaC::ex& e, bool to_cos);

// e expanded with sin^2 = 1 - cos^2 (or cos^2 = 1 - sin^2) when that has fewer nodes, else e:
// cos^2 eps + sin^2 eps becomes eps. Exact; for coefficients that later stages work on.
GiNaC::ex pythagorean_reduced(const GiNaC::ex& e);

// The terms of an expanded sum grouped by their degree in x, each with x^degree divided out: the
// coefficients coeff(x, n) of every n, highest first, as the terms that sum to them, in one pass
// over the sum (coeff for each n would pass over it once per degree).
std::map<int, GiNaC::exvector, std::greater<int>> terms_by_degree(const GiNaC::ex& expanded, const GiNaC::ex& x);

// The polynomial p in s with every s^n written square^(n div 2) s^(n mod 2), expanded: p reduced
// by the relation s^2 = square (of a root, or of a sine with square = 1 - cos^2).
GiNaC::ex reduce_square_powers(const GiNaC::ex& p, const GiNaC::symbol& s, const GiNaC::ex& square);

// Quotient and remainder of polynomials in `x` whose coefficients are
// rational functions of anything else (parameters, other variables):
// a = q b + r with deg_x r < deg_x b.  GiNaC::quo/rem take polynomials over
// the rationals only and return a `fail` object otherwise; this never does.
// Throws std::invalid_argument if `b` is zero or either is no polynomial in x.
std::pair<GiNaC::ex, GiNaC::ex> divide_in(const GiNaC::ex& a, const GiNaC::ex& b,
                                          const GiNaC::symbol& x);

// Calls of unknown (user) functions and their derivatives inside `e`.
GiNaC::exset unknown_function_calls(const GiNaC::ex& e);

}  // namespace idapbc::expr
