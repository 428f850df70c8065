// Positive definiteness that rounding cannot fool (internal to the control stage).
//
// Sylvester's criterion through the pivots of a symmetric Gaussian elimination
// (LDL^T without pivoting: a symmetric matrix is positive definite iff every pivot
// is positive). Entries that are rational at the parameter values are eliminated
// exactly, in rational arithmetic; otherwise every entry is evaluated to 60 digits
// and a pivot counts only when it clears a margin of 1e-40 times the largest entry
// (the rounding of the elimination is far below that for the sizes we meet), so a
// matrix that is singular up to rounding is "undecided", never "positive".
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace idapbc::control::detail {

// GiNaC's working precision (its global Digits), raised for a scope and restored after it.
class Precision {
 public:
  explicit Precision(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~Precision() { GiNaC::Digits = saved_; }
  Precision(const Precision&) = delete;
  Precision& operator=(const Precision&) = delete;

 private:
  long saved_;
};

enum class Definite { positive, not_positive, undecided };

struct Definiteness {
  Definite verdict = Definite::undecided;
  bool exact = false;  // rational arithmetic (else 60 digits with the margin)
};

// The verdict for the symmetric matrix `m` with `values` substituted (its entries must
// then be constants).
Definiteness positive_definite(const std::vector<std::vector<GiNaC::ex>>& m, const GiNaC::exmap& values);

}  // namespace idapbc::control::detail
