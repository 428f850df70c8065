// Equilibrium assignment (internal to the control stage; see control.hpp).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "idapbc/control/control.hpp"
#include "idapbc/core/deadline.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::control::detail {

// H_d = E + Phi(xi(x)) near x*: the part of H_d that Phi shapes.
struct Shaping {
  std::vector<GiNaC::symbol> coordinates;  // x (PCH) or q (mechanical)
  GiNaC::ex E;                             // H + H_p, or V_p
  std::vector<GiNaC::ex> invariants;       // xi(x)
  GiNaC::exmap point;                      // x* (coordinates only)
  GiNaC::exmap parameters;                 // parameter values
};

// Phi from the spec (checked) or chosen; fills everything but the final
// check of H_d. Throws UserError for a bad design.Phi.
Equilibrium choose_phi(const Shaping& s, const spec::Spec& spec, const Deadline& deadline);

// Phi(xi(x)): the chosen Phi with the invariants substituted.
GiNaC::ex phi_of_x(const Equilibrium& e, const std::vector<GiNaC::ex>& invariants);

// The final, independent check on the complete H_d: grad H_d(x*) = 0
// (symbolically, else numerically at the parameter values) and the
// eigenvalues of its Hessian at x* (`point` covers every coordinate of H_d).
void check_minimum(Equilibrium& e, const GiNaC::ex& H_d, const std::vector<GiNaC::symbol>& coordinates,
                   const GiNaC::exmap& point, const GiNaC::exmap& parameters, const Deadline& deadline);

}  // namespace idapbc::control::detail
