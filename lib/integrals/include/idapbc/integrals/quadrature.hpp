// Antiderivatives in one variable (GiNaC integrates only polynomials).
//
// Rules, tried in order: linearity; powers of linear forms; exp, sin, cos,
// tan, sec, log of linear forms; polynomial times exp/sin/cos of a linear
// form (integration by parts); rational functions (polynomial division and
// partial fractions over the factors GiNaC's factor() finds, giving log and
// atan terms); derivative-divides substitution. Every result is
// differentiated back and compared with the integrand: a wrong
// antiderivative is never returned, only "cannot integrate" (nullopt).
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace idapbc::integrals {

std::optional<GiNaC::ex> integrate(const GiNaC::ex& f, const GiNaC::symbol& x);

}  // namespace idapbc::integrals
