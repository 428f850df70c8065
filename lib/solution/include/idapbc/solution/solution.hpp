// The solution stage: the matching PDEs solved and verified.
//
// For the PDEs X_a u = f_a of one unknown: the Lie closure of the X_a
// (brackets added until the span stops growing; the number of invariants
// is n minus its rank), the compatibility of the right-hand sides
// ([X_i, X_j] = sum c_k X_k requires X_i f_j - X_j f_i = sum c_k f_k, else
// `incompatible` with that obstruction), the common invariants, a
// particular solution, and u = Phi(invariants) + particular. Quasi-linear
// equations (P, R depending on u) get n first integrals in (x, u) and the
// implicit solution Phi(...) = 0. Every invariant and particular solution
// is substituted back into every PDE (METHOD.md, "Verifying an answer").
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/deadline.hpp"
#include "idapbc/core/status.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/integrals/first_integrals.hpp"
#include "idapbc/matching/kinetic.hpp"
#include "idapbc/pfaffian/pfaffian.hpp"

namespace idapbc::solution {

struct Solved {
  Status status = Status::unsolved;  // solved, partial, incompatible, unsolved
  std::string reason;                // why not solved, for people
  GiNaC::symbol unknown;
  std::vector<GiNaC::symbol> variables;  // of the invariants: x, or (x, u) if implicit
  bool implicit = false;
  std::size_t closure_rank = 0;
  std::size_t expected_invariants = 0;
  std::vector<integrals::Invariant> invariants;
  std::optional<GiNaC::ex> particular;
  std::string particular_method;
  std::optional<GiNaC::ex> multiplier;  // linear in u: u = multiplier*Phi(...) + particular
  std::optional<GiNaC::ex> obstruction;
  bool verified = false;
  Evidence verified_by = Evidence::none;  // symbolic or numeric, when verified
  bool timed_out = false;
};

// Mechanical specs: the kinetic-energy matching and its solution.
struct Kinetic {
  std::vector<GiNaC::ex> conditions;  // the KE PDEs (each = 0), J_2 eliminated
  std::string function;               // the unknown of M_d solved for, e.g. lambda3
  std::optional<Solved> pde;          // the KE PDE's solution (first integrals in (q, f))
  std::optional<GiNaC::ex> solution;  // f(q): the family with C free, or with C chosen
  std::string family;                 // f(q) = ... with the free constant C
  std::string choice;                 // why this C (or that C is free)
  // A one-constant family of M_d: the constant, while it is free (M_d, J_2 and the potential-
  // energy solution are then symbolic in it, solved once), and its admissible values, in the
  // order tried (M_d nonsingular and positive definite at x*). The control stage chooses one
  // (instantiate below).
  std::optional<GiNaC::symbol> constant;
  std::vector<GiNaC::numeric> candidates;
  std::optional<GiNaC::matrix> M_d, J_2;
  std::optional<bool> M_d_positive;   // at the equilibrium, with the parameter values
  bool verified = false;              // KE matching holds for all p with M_d and J_2
  Status status = Status::unsolved;   // solved, incompatible, unsolved
  std::string reason;
  std::optional<GiNaC::ex> H_d;       // p' M_d^-1 p / 2 + V_d (with Phi)
  bool timed_out = false;             // the time limit was reached in this stage
  // Several unknowns (or one with algebraic conditions): each function's value, the constants
  // introduced (integration constants; a free function's), which are parameters of the design
  // (their values are the model's), the functions no condition determines, and the steps and
  // cases of the solution in order.
  struct Constant {
    GiNaC::symbol symbol;
    std::string role;
  };
  std::vector<std::pair<std::string, GiNaC::ex>> functions;
  std::vector<Constant> constants;
  std::vector<std::string> free;
  std::vector<std::string> steps;
  std::vector<std::string> J2_free;   // J_2's parameters left free by the matching (taken 0)
};

struct Solution {
  pfaffian::Pfaffian pfaffian;  // with the combinations used filled in
  std::vector<Solved> solutions;
  std::optional<Kinetic> kinetic;
  double milliseconds = 0;
  bool timed_out() const;
  // solved only if every solution is solved and verified.
  Status status() const;
};

// The matching PDEs solved and verified. Mechanical specs with M_d (or M_d M^-1) unknown:
// solve_potential(solve_kinetic(p)), the two stages below.
Solution solve(const pfaffian::Pfaffian& p, const Deadline& deadline);

// Mechanical specs with M_d unknown, stage 1: the kinetic-energy matching (J_2 eliminated)
// solved for M_d's unknown function; a one-constant family kept symbolic. The input of stage 2.
struct KineticStage {
  pfaffian::Pfaffian pfaffian;     // the spec's, M_d with its unknown
  matching::Kinetic matching;      // the KE conditions with J_2's parameters
  Kinetic kinetic;                 // status, conditions, family, admissible constants, reason
  GiNaC::exmap solved;             // the unknown f(q) and its derivatives -> their solution
  std::optional<GiNaC::exmap> first_constant;  // the family at its first admissible constant
  GiNaC::ex first_value;           // f(q) there
  double milliseconds = 0;
};
// A time limit keeps the conditions and what was found (kinetic.timed_out); the computer
// algebra giving up is `unsolved` with the reason.
KineticStage solve_kinetic(const pfaffian::Pfaffian& p, const Deadline& deadline);

// Stage 2: M_d and J_2 from the kinetic stage (the matching checked for all p), and the
// potential-energy PDE with that M_d. A family whose PDE does not go through with its constant
// symbolic is taken at its first admissible constant.
Solution solve_potential(const KineticStage& k, const Deadline& deadline);

// The solution with M_d's free family constant set to `value` (kinetic->constant, one of
// kinetic->candidates): every expression of the family substituted, the PDE solution checked
// again by substitution (each invariant still annihilated and the invariants still
// independent, the particular solution still one), M_d(q*) checked again. Nullopt when the
// instance degenerates. A pure function: `s` is not changed.
std::optional<Solution> instantiate(const Solution& s, const GiNaC::numeric& value);

// The general solution as text: "Phi(phi_1, ...) + particular" or
// "Phi(phi_1, ...) = 0" (implicit).
std::string general_solution(const Solved& s, expr::Style style = expr::Style::input);

}  // namespace idapbc::solution
