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
  std::optional<GiNaC::ex> solution;  // the chosen f(q)
  std::string family;                 // f(q) = ... with the free constant C
  std::string choice;                 // why this C
  bool more_choices = false;          // another admissible C follows the chosen one
  std::vector<int> passed_over;       // admissible constants skipped on request
  std::optional<GiNaC::matrix> M_d, J_2;
  std::optional<bool> M_d_positive;   // at the equilibrium, with the parameter values
  bool verified = false;              // KE matching holds for all p with M_d and J_2
  Status status = Status::unsolved;   // solved, incompatible, unsolved
  std::string reason;
  std::optional<GiNaC::ex> H_d;       // p' M_d^-1 p / 2 + V_d (with Phi)
  bool timed_out = false;             // the time limit was reached in this stage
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

struct SolveOptions {
  // Mechanical specs whose M_d has a one-constant family: pass over the first
  // `skip_constants` admissible constants (the pipeline asks for the next one when
  // the equilibrium cannot be assigned with the first).
  std::size_t skip_constants = 0;
};

Solution solve(const pfaffian::Pfaffian& p, const Deadline& deadline, const SolveOptions& options = {});

// The general solution as text: "Phi(phi_1, ...) + particular" or
// "Phi(phi_1, ...) = 0" (implicit).
std::string general_solution(const Solved& s, expr::Style style = expr::Style::input);

}  // namespace idapbc::solution
