// The control stage: H_d and the feedback law, with the free function Phi
// of the invariants kept symbolic (its choice is the equilibrium
// assignment's job), and the closed loop checked symbolically.
//
// PCH:        H_d = H + Phi(xi) + H_p,
//             u = (g'g)^-1 g' ((J_d - R_d) grad H_d - (J - R) grad H).
// Mechanical: H_d = p' M_d^-1 p / 2 + V_d, V_d = Phi(xi) + V_p, and the paper's eq. (3a)
//             tau = (G'G)^-1 G' (grad_q H - M_d M^-1 grad_q H_d + (J_2 - G K_v G') M_d^-1 p).
// The closed loop is compared with the target (J_d - R_d) grad H_d (for mechanical systems
// the target of the paper's eq. 2a); the difference must vanish identically, Phi included.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "idapbc/solution/solution.hpp"

namespace idapbc::control {

struct Controller {
  GiNaC::ex H_d;                      // with Phi(xi) symbolic
  std::vector<GiNaC::ex> u;           // one per input
  bool closed_loop_verified = false;  // closed loop == target, identically
  std::string verified_by;
  std::string reason;                 // when no controller is given
};

// Nullopt when the solution is not complete (nothing to build on).
std::optional<Controller> build_controller(const solution::Solution& s, const Deadline& deadline);

}  // namespace idapbc::control
