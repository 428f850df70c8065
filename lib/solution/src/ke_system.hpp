// Internal to the solution stage: the kinetic-energy conditions of M_d's unknown functions.
//
// One unknown (the classical case, mechanical.cpp): its conditions are a quasi-linear PDE in
// (args, f) whose first integrals give a one-constant family. Several unknowns (solve_system):
// the conditions are solved one at a time, as a sequence of steps, each recorded:
//   - an algebraic condition (no derivatives) is factored; each factor is a case, tried in a
//     fixed order, and solved for an unknown that occurs in it as A f^k + B;
//   - a condition with derivatives of one unknown is that unknown's PDE (or ODE), solved by the
//     first-integral machinery: f = F(q, C) with a new integration constant C;
//   - with derivatives of several, the first of them in the spec's order is solved for, the
//     others in the condition are left free;
//   - before these, conditions with derivatives that form a first-order system in their unknowns
//     (one argument, as many conditions as unknowns, linear in the derivatives) are solved
//     together: its first integrals (for constant coefficients, from A's left eigenvectors) = C_k
//     replace them as algebraic conditions;
// and the result substituted into the remaining conditions. Functions that no condition
// determines are free: each is taken as a new constant, named and reported. Every constant is
// then the control stage's to choose (a tuned parameter, box [-10, 10]) unless the spec names it.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/model/model.hpp"
#include "solve_one.hpp"

namespace idapbc::solution::ke {

// One unknown function f(args) of M_d.
struct Unknown {
  GiNaC::ex call;  // f(q1, ...)
  std::string name;
  std::vector<GiNaC::symbol> args;
};

// A kinetic-energy condition without the factors that are nonzero wherever M_d is admissible
// (powers of det(M_d), the content); see ke_system.cpp.
GiNaC::ex essential_part(const GiNaC::ex& c, const GiNaC::ex& det);

// f(args) -> value and each first derivative D[k](f)(args) -> d value / d args[k].
GiNaC::exmap substitution(const Unknown& f, const GiNaC::ex& value);

// The conditions in `conditions` on f alone as first-order PDEs in (args, f) (written with the
// symbol u for f); a reason when they are not.
struct Pdes {
  std::vector<matching::Pde> pdes;
  std::string reason;  // empty when built
};
Pdes one_unknown_pdes(const std::vector<GiNaC::ex>& conditions, const Unknown& f, const GiNaC::symbol& u,
                      const std::vector<GiNaC::symbol>& coordinates);

// A first integral of f's PDE of the form A (u - u1)^k + B (A, B, u1 free of u, k != 0) gives the family
// u = u1 + ((C - B)/A)^(1/k) (the branch `sign` when k is even); an explicit solution f = Phi + particular
// of a linear PDE gives u = C - (-particular). Nullopt when none.
struct FamilyForm {
  GiNaC::ex A, B;
  int power = 1;       // k (negative for Bernoulli's and Riccati's substitutions)
  GiNaC::ex shift = 0;  // u1: the first integral is A (u - u1)^k + B
};
std::optional<FamilyForm> family_form(const Solved& s, const GiNaC::symbol& u);

// A first-order ODE P u' = R(u) that a substitution makes linear (linear, Bernoulli, Riccati
// with a root of R as its known solution), solved with the integrating factor; see the .cpp.
std::optional<FamilyForm> ode_by_substitution(const matching::Pde& pde, const GiNaC::symbol& u);
GiNaC::ex family_value(const FamilyForm& f, const GiNaC::ex& C, int sign);

// A constant the kinetic stage introduced: an integration constant or a free function's.
struct Constant {
  GiNaC::symbol symbol;
  std::string role;                      // "integration constant of m11", "m22 (free)"
  std::optional<GiNaC::numeric> value;   // the spec's value when it names the constant
  std::optional<std::pair<GiNaC::numeric, GiNaC::numeric>> box;  // the spec's design.tune box
  GiNaC::numeric written;                // the first value for which M_d(q*) > 0 (or nonsingular)
};

struct System {
  bool solved = false;
  std::string reason;                               // when not solved
  std::vector<std::pair<std::string, GiNaC::ex>> values;  // function -> value, spec order
  GiNaC::exmap substitution;                        // every call and first derivative -> value
  std::vector<Constant> constants;
  std::vector<std::string> free;                    // functions no condition determines
  std::vector<std::string> steps;                   // each step and case, in order
  std::vector<Solved> pdes;                         // the one-unknown PDEs solved on the way
};

// The conditions solved for the unknowns (in the spec's order), verified by substitution, with
// M_d nonsingular and, where x* is given, positive definite there for some value of the
// constants. `table` names the new constants.
System solve_system(const std::vector<GiNaC::ex>& conditions, const std::vector<Unknown>& unknowns,
                    const model::Model& m, expr::SymbolTable& table, const Deadline& deadline);

}  // namespace idapbc::solution::ke
