// The model stage: a spec checked into a consistent system.
//
// Checks shapes against the number of states, skew-symmetry of J, J_d,
// symmetry and positive semidefiniteness of R, R_d (decided numerically
// where it can be: constant matrices at the parameter values, state-
// dependent ones at the equilibrium; otherwise a warning), full column rank
// of g and G, nonsingular M, symmetric M and M_d.
#pragma once

#include <ginac/ginac.h>

#include "idapbc/core/error.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::model {

struct Model {
  spec::Spec spec;
  std::vector<GiNaC::symbol> coordinates;  // states, q, or the pde's variables
  GiNaC::exmap parameter_values;           // parameters that have a value
  GiNaC::exmap equilibrium;                // coordinate -> value (empty if not given)

  // pch: dx/dt = (J - R) grad H + g u; design J_d, R_d (defaults J, R).
  GiNaC::ex H;
  GiNaC::matrix J, R, g, J_d, R_d;

  // mechanical: M(q), V(q), G(q); design M_d (default M) and M_d M^-1.
  GiNaC::ex V;
  GiNaC::matrix M, G, M_d, Md_Minv, Kv;
  bool kinetic_shaping = false;  // M_d or Md_Minv given

  Diagnostics diagnostics;
};

// Throws UserError when the spec is inconsistent.
Model build_model(const spec::Spec& spec);

// Smallest eigenvalue of a symmetric matrix of numbers (Jacobi's method).
double min_eigenvalue(const std::vector<std::vector<double>>& a);
// All eigenvalues of a symmetric matrix of numbers, ascending.
std::vector<double> eigenvalues(const std::vector<std::vector<double>>& a);

}  // namespace idapbc::model
