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
// A one-constant family of M_d is kept symbolic (Kinetic::constant) when the matching and the
// potential-energy PDE go through so; else its first admissible constant is taken.
void solve_mechanical(Solution& out, const Deadline& deadline);

// M_d positive definite at the equilibrium, at the parameter values (a numeric pre-check for
// the admissible constants; the controller's certificate is exact); nullopt without x* or a
// numeric value.
std::optional<bool> md_positive(const GiNaC::matrix& M, const model::Model& m);

// Every entry with `s` substituted, in normal form.
GiNaC::matrix subs_matrix(const GiNaC::matrix& M, const GiNaC::exmap& s);

}  // namespace idapbc::solution
