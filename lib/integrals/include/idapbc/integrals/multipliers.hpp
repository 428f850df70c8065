// Multiplier combinations (the paper's method; Sneddon ch. 1-2): on the characteristics
// of X = sum P_i d/dx_i, every 1-form sum lambda_i dx_i with sum lambda_i P_i = 0 vanishes.
// If the form is exact it is d phi, and phi is an invariant; in three variables, if it only
// passes the curl test X . curl X = 0 (integrable), mu (lambda . dx) = dU for some mu, and
// Sneddon's staged method finds U: hold x3 fixed and solve lambda_1 dx_1 + lambda_2 dx_2 = 0
// as U(x1, x2; x3) = c, then mu = U_x1/lambda_1, K = mu lambda_3 - U_x3 depends on x only
// through U and x3, and dU + K(U, x3) dx3 = 0 is an ODE.
//
// The multipliers are found by undetermined coefficients over the field of the parameters,
// in two families: lambda_i of degree <= 1 in x, and lambda_i = c_i / x_i (logarithmic
// invariants, such as b log x1 - a log x2 for symbolic a, b). Exactness is linear in the
// coefficients and imposed as further equations. Only rational coefficients P_i are
// handled; other fields are left to the other methods. Every result is checked.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/integrals/ansatz.hpp"

namespace idapbc::integrals {

struct PfaffianIntegral {
  GiNaC::ex value;                    // phi, constant on the Pfaffian equation's solutions
  std::string method;                  // "exact" or "integrable (...), Sneddon's staged method ..."
  std::vector<GiNaC::ex> multipliers;  // lambda
};

// A first integral of the Pfaffian equation sum lambda_i dx_i = 0: the potential if the form
// is exact, else (three variables, curl test passed) by the staged method; nullopt otherwise.
std::optional<PfaffianIntegral> integrate_pfaffian(const std::vector<GiNaC::ex>& lambda,
                                                   const std::vector<GiNaC::symbol>& x);

// Invariants of X from multiplier combinations (see above), each checked: X phi = 0.
std::vector<PfaffianIntegral> multiplier_invariants(const Operator& op,
                                                    const std::vector<GiNaC::symbol>& x,
                                                    const Deadline& deadline);

}  // namespace idapbc::integrals
