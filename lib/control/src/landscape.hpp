// Whether some Phi can make x* a strict minimum of H_d, as a function of constants of the
// design (internal to the control stage).
//
// With E the part of H_d that Phi does not shape (equilibrium.hpp) and xi the invariants, x* is
// assignable iff grad E(x*) lies in the span of the invariants' gradients (grad E + Jx' a = 0
// for some a, the gradient of Phi at xi*) and the Hessian B = Hess E + sum a_j Hess xi_j at x*,
// restricted to the kernel of Jx (the directions Phi cannot shape), is positive definite; for
// mechanical systems also M_d(q*), whose inverse is the Hessian in p. These pieces are derived
// symbolically once, with the constants being chosen kept as symbols and every other parameter
// at its value, and compiled; `score` then evaluates them at a point in microseconds.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "dense.hpp"
#include "equilibrium.hpp"
#include "idapbc/core/deadline.hpp"
#include "idapbc/expr/compile.hpp"

namespace idapbc::control::detail {

// The pieces at x*, symbolic.
struct Pieces {
  std::vector<GiNaC::ex> g0;                              // grad E, n
  std::vector<std::vector<GiNaC::ex>> Jx;                 // k x n
  std::vector<std::vector<GiNaC::ex>> HE;                 // n x n
  std::vector<std::vector<std::vector<GiNaC::ex>>> Hxi;   // k of n x n
  std::vector<std::vector<GiNaC::ex>> Md;                 // M_d(q*), m x m (empty for PCH)
};

// The pieces of `s` at x* (`Md`: M_d(q), or empty), with the values in `values` substituted.
Pieces pieces(const Shaping& s, const GiNaC::matrix* Md, const GiNaC::exmap& values, const Deadline& deadline);

class Landscape {
 public:
  // `free` are the constants left symbolic; every other parameter takes its value in
  // s.parameters. Throws std::invalid_argument when some symbol has no value.
  Landscape(const Shaping& s, const GiNaC::matrix* Md, const std::vector<GiNaC::symbol>& free,
            const Deadline& deadline);

  struct Score {
    bool defined = false;      // every piece finite at the point
    bool gradient = false;     // grad H_d(x*) = 0 can be had with some Phi
    double margin = 0;         // smallest eigenvalue of the restricted Hessian / its scale
    bool feasible() const { return defined && gradient && margin > 1e-9; }
  };
  Score score(const std::vector<double>& t) const;
  std::size_t dimension() const { return free_.size(); }

 private:
  std::vector<GiNaC::symbol> free_;
  std::size_t n_ = 0, k_ = 0, m_ = 0;
  std::optional<expr::Compiled> program_;
  mutable std::vector<double> out_;
};

}  // namespace idapbc::control::detail
