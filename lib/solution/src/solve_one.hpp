// Internal to the solution stage: the solver of one unknown's PDEs, and
// the mechanical (kinetic, then potential energy) flow.
#pragma once

#include "idapbc/solution/solution.hpp"

namespace idapbc::solution {

// `values`: the parameters' values (some methods depend on a sign in the parameters).
Solved solve_one(const std::vector<const matching::Pde*>& pdes, const Deadline& deadline,
                 std::vector<pfaffian::System>& systems, const GiNaC::exmap& values = {});

// Kinetic-energy matching solved for the unknowns of M_d, then the
// potential-energy PDE with the solved M_d. Fills out.kinetic, out.solutions
// and replaces out.pfaffian by the potential-energy PDE's.
// `skip`: pass over that many admissible constants of M_d's family.
void solve_mechanical(Solution& out, const Deadline& deadline, std::size_t skip = 0);

}  // namespace idapbc::solution
