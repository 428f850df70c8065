// First integrals of first-order ODEs in two variables, dy/dx = Py/Px
// (Sneddon ch. 1; the classic classes): separable, linear in y (or in x),
// Bernoulli in y (or in x), exact, integrating factor of one variable,
// homogeneous of degree 0, Riccati with a particular solution k x^m.
// Other symbols in Px, Py are constants. Every result is checked.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace idapbc::integrals {

struct OdeIntegral {
  GiNaC::ex value;     // phi(x, y), constant along solutions
  std::string method;  // "separable", "linear", "exact", ...
};

std::optional<OdeIntegral> ode_first_integral(const GiNaC::ex& Px, const GiNaC::ex& Py,
                                              const GiNaC::symbol& x, const GiNaC::symbol& y);

}  // namespace idapbc::integrals
