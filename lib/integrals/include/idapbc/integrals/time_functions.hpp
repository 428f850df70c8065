// Time functions of a vector field X = sum P_i d/dx_i: functions tau with X tau = 1, the
// time along the characteristics. Two of them give an invariant, tau_a - tau_b, and one
// gives a particular solution of X u = R whenever R is an invariant: u = R tau
// (tau is the flow-box coordinate along X; the invariants are the others). They reach what
// closed pairs miss when the characteristics are helices or spirals, whose invariants need
// an angle:
// x3 + (B/n) atan(...) for X = -n x2 d1 + n (x1 + a) d2 - B d3.
//
// Candidates psi, each kept when g = X psi is a nonzero invariant (X g = 0), as tau = psi/g:
//   - the variables x_i (g = P_i);
//   - int dx_i / P_i when P_i depends on x_i alone (quadrature.hpp);
//   - for a pair (x_i, x_j) on which X is affine with constant coefficients,
//     (P_i, P_j) = A (x_i - x0_i, x_j - x0_j), det A != 0: with complex eigenvalues
//     alpha +- i beta, the angle atan(w2/w1) (g = -beta) and log(w1^2 + w2^2) (g = 2 alpha)
//     in the coordinates w that bring A to its real normal form; with real eigenvalues
//     lambda, log(l) for the left eigenvectors' linear forms l (g = lambda).
// Every result is checked: X tau = 1 holds for all that are returned.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/integrals/ansatz.hpp"

namespace idapbc::integrals {

struct TimeFunction {
  GiNaC::ex psi;     // the candidate
  GiNaC::ex rate;    // g = X psi, an invariant (constant or not), nonzero
  std::string origin;
  GiNaC::ex tau() const { return psi / rate; }
};

// Time functions of X (each checked: X psi = rate, X rate = 0, rate != 0). The sign of an
// affine pair's discriminant (rotation or not) is judged at `values` (the parameters' values)
// when they give it a number, else at random positive values of the parameters, and the pair
// is passed over when that sign is not the same at all of them.
std::vector<TimeFunction> time_functions(const Operator& op, const std::vector<GiNaC::symbol>& x,
                                         const Deadline& deadline, const GiNaC::exmap& values = {});

// The angles and logarithms of the affine pairs of every field (whether or not they are time
// functions of it: log(x^2 + y^2) is an invariant of a rotation), for an ansatz's basis.
std::vector<GiNaC::ex> time_atoms(const std::vector<Operator>& ops, const std::vector<GiNaC::symbol>& x,
                                  const Deadline& deadline, const GiNaC::exmap& values = {});

// Invariants tau_a - tau_b from pairs of time functions, as psi_a - (g_a/g_b) psi_b, or as
// F exp(-(g_a/g_b) psi_b) when psi_a = log F. Not checked for independence.
struct TimeInvariant {
  GiNaC::ex value;
  std::string method;  // the two time functions' origins
};
std::vector<TimeInvariant> time_invariants(const std::vector<TimeFunction>& ts);

}  // namespace idapbc::integrals
