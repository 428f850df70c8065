// Internal to the solution stage: the solver of one unknown's PDEs, and
// the mechanical (kinetic, then potential energy) flow.
#pragma once

#include "idapbc/solution/solution.hpp"

namespace idapbc::solution {

// `values`: the parameters' values (some methods depend on a sign in the parameters).
Solved solve_one(const std::vector<const matching::Pde*>& pdes, const Deadline& deadline,
                 std::vector<pfaffian::System>& systems, const GiNaC::exmap& values = {});

// An invariant in a tidy form: denominators and constant factors removed, common factors
// collected, no leading minus (unchanged where GiNaC gives up).
GiNaC::ex tidy(const GiNaC::ex& phi, const std::vector<GiNaC::symbol>& x);

// "the computer algebra gave up (GiNaC: ...)": the reason given for `unsolved` when GiNaC gives
// up outside the methods (which then just find nothing).
std::string gave_up_reason(const std::exception& e);

// M_d positive definite at the equilibrium, at the parameter values (a numeric pre-check for
// the admissible constants; the controller's certificate is exact); nullopt without x* or a
// numeric value.
std::optional<bool> md_positive(const GiNaC::matrix& M, const model::Model& m);

// Every entry with `s` substituted, in normal form.
GiNaC::matrix subs_matrix(const GiNaC::matrix& M, const GiNaC::exmap& s);

}  // namespace idapbc::solution
