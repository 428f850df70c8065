// The control stage: H_d, the choice of the free function Phi that makes
// the desired equilibrium a strict minimum of H_d, and the feedback law,
// with the closed loop checked symbolically.
//
// PCH:        H_d = H + Phi(xi) + H_p,
//             u = (g'g)^-1 g' ((J_d - R_d) grad H_d - (J - R) grad H).
// Mechanical: H_d = p' M_d^-1 p / 2 + V_d, V_d = Phi(xi) + V_p, and the paper's eq. (3a)
//             tau = (G'G)^-1 G' (grad_q H - M_d M^-1 grad_q H_d + (J_2 - G K_v G') M_d^-1 p).
// The closed loop is compared with the target (J_d - R_d) grad H_d (for mechanical systems
// the target of the paper's eq. 2a); the difference must vanish identically.
//
// Equilibrium assignment: with E = H + H_p (PCH) or V_p (mechanical, in q), the spec's Phi
// or Phi(xi) = a'(xi - xi*) + kappa |xi - xi*|^2 / 2 with a solving grad H_d(x*) = 0
// (linear) and kappa > 0 making the Hessian of H_d at x* positive definite. That is possible
// iff the Hessian of E + a'xi restricted to the kernel of the invariants' Jacobian at x* is
// positive definite (Finsler's lemma); otherwise no Phi gives a strict minimum with a positive
// definite Hessian, and the restricted Hessian is reported instead of a controller.
#pragma once

#include <ginac/ginac.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/error.hpp"
#include "idapbc/solution/solution.hpp"

namespace idapbc::control {

// What stopped the region-of-attraction estimate along the ray that set its level (region.hpp).
enum class RegionLimit {
  sampling_box,    // the ray reached the edge of the sampling box
  critical_point,  // grad H_d (nearly) vanishes: another critical point of H_d
  not_increasing,  // H_d stops increasing along the ray (a saddle or ridge nearby)
  M_d,             // M_d(q) (nearly) singular: a Cholesky pivot below 1% of its value at x*
  denominator,     // a denominator of H_d, u or the plant near zero (below 1% of its value at x*)
  logarithm,       // a logarithm's argument near zero
  root,            // the base of a non-integer power (sqrt) near zero
  assume,          // a state of the spec's assume (positive, nonzero) near 0
  non_finite,      // H_d or its gradient is not finite
};

// An estimate of the region of attraction: the level c such that the connected component of
// {H_d <= H_d(x*) + c} containing x* stays where the design is valid, sampled along rays from
// x* (region.hpp says what is sampled and the rule).
struct Region {
  bool estimated = false;
  std::string reason;             // why not estimated
  double level = 0;               // c
  double limit_level = 0;         // the smallest level at which a sampled ray met a limit
  RegionLimit limited_by = RegionLimit::sampling_box;
  std::optional<GiNaC::ex> limit_expression;  // the denominator or argument that crossed zero
  std::vector<double> lo, hi;     // a box around the sampled component, per coordinate
  std::vector<double> boundary_point;  // on the limiting ray, H_d = H_d(x*) + c
  std::size_t rays = 0, samples = 0;   // directions sampled, evaluations of H_d
  double radius = 0;              // the sampling box: |x_i - x*_i| <= radius max(|x*_i|, 1)
};

// The region estimate, whose sampling (floating-point work on a compiled program, no computer
// algebra) may still run on a second thread while the caller goes on (the results are printed
// meanwhile); reading it waits for that thread. The answer is the one computed in place. Copies
// share the one estimate; read it on the thread that uses GiNaC (finishing it builds the
// limiting expression).
class PendingRegion {
 public:
  struct State;  // region.cpp
  PendingRegion() = default;
  PendingRegion(Region r);
  explicit PendingRegion(std::shared_ptr<State> s) : state_(std::move(s)) {}
  bool has_value() const { return state_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  const Region& operator*() const;  // waits for the sampling (has_value() first, as with optional)
  const Region* operator->() const { return &**this; }

 private:
  std::shared_ptr<State> state_;
};

// H_d and u for one choice of Phi.
struct Law {
  GiNaC::ex H_d;
  std::vector<GiNaC::ex> u;           // one per input
  bool closed_loop_verified = false;  // closed loop == target, identically
  Evidence verified_by = Evidence::none;
};

// A condition on the design's constants for x* to be assignable ("what to change"): in the
// constants of the design (those of J_d, R_d, M_d, x*, the tuned ones), every other parameter
// at its value, positive factors removed.
struct Condition {
  enum class Relation { positive, zero };
  GiNaC::ex expression;                // > 0 or = 0
  Relation relation = Relation::positive;
  std::string what;                    // where it comes from, for people
  std::string bound;                   // solved for its one constant, if linear ("c3 < -0.9")
  std::optional<bool> holds;           // at the spec's values
};

struct Equilibrium {
  bool given = false;                 // the spec has design.equilibrium
  bool assignable = false;            // a Phi was found (or given) with a strict minimum at x*
  std::string reason;                 // why not
  GiNaC::exmap point;                 // x* (mechanical: q* and p = 0)
  std::vector<GiNaC::symbol> coordinates;  // of the point, in order
  std::vector<GiNaC::symbol> xi;      // names of the invariants in Phi: xi1, xi2, ...
  std::vector<GiNaC::ex> xi_star;     // the invariants at x*
  std::optional<GiNaC::ex> Phi;       // the chosen Phi(xi1, ...)
  bool user_Phi = false;              // given by the spec
  std::vector<GiNaC::ex> a;           // linear coefficients (automatic choice)
  std::optional<GiNaC::ex> kappa;     // quadratic gain (automatic choice)
  std::optional<bool> grad_zero;      // grad H_d(x*) = 0, symbolically
  Evidence grad_verified_by = Evidence::none;
  std::optional<bool> hessian_positive;  // proved at the parameter values (definite.hpp)
  bool hessian_exact = false;         // proved in rational arithmetic (else 60 digits, margin)
  PendingRegion region;               // region of attraction (region.hpp), with a chosen law only
  std::vector<double> eigenvalues;    // of the Hessian of H_d at x*, ascending (for people)
  bool ill_conditioned = false;       // smallest/largest eigenvalue below kIllConditioned
  std::vector<std::vector<double>> restricted_hessian;  // on the kernel of d xi(x*)
  std::vector<double> restricted_eigenvalues;
  std::optional<double> margin;       // smallest restricted eigenvalue / scale (landscape.hpp)
  bool kappa_given = false;           // design.kappa
  std::vector<Condition> conditions;  // when not assignable: what the constants must satisfy
  bool proved = false;                // not assignable for every value of the design constants
  std::string proof;                  // that proof, for people (also at the end of `reason`)
};

// The constants chosen by the design search (design.tune and M_d's family constant).
struct DesignChoice {
  std::vector<std::pair<GiNaC::symbol, GiNaC::numeric>> values;  // in the order of the spec
  double margin = 0;            // the landscape's margin at the values
  std::string method;           // for people: grid, refinement, rounding, evaluations
};

// A minimum whose smallest/largest Hessian eigenvalue is below this is reported as ill
// conditioned (a warning): the closed loop converges, but slowly along some direction.
inline constexpr double kIllConditioned = 1e-6;

struct Controller {
  Law general;                        // Phi symbolic
  std::optional<Law> chosen;          // with the chosen Phi (only when assignable: a certificate)
  Equilibrium equilibrium;
  std::string reason;                 // when something could not be built
  bool timed_out = false;             // the time limit was reached in this stage
  std::vector<Warning> warnings;      // e.g. an ill-conditioned minimum
  // When M_d has a free family constant: the solution with the constant this controller
  // chose (solution::instantiate), which the results report.
  std::optional<solution::Solution> solution;
  std::optional<DesignChoice> design_choice;  // with design.tune or a family constant
  // The law to report: the chosen one if any, else the general one.
  const Law& law() const { return chosen ? *chosen : general; }
};

// Nullopt when the solution is not complete (nothing to build on). Throws
// UserError for a bad design.Phi. A free family constant of M_d is chosen here: its
// admissible values in turn, each on an instance of the solution (no PDE is solved again),
// the first for which x* is assigned, else the first.
std::optional<Controller> build_controller(const solution::Solution& s, const Deadline& deadline);

}  // namespace idapbc::control
