// Linear algebra over rational functions without a normal form per step: the rows are
// cleared of their denominators first, so that GiNaC works on polynomials (exact
// arithmetic, expand only) and the one normal form comes at the end.
#pragma once

#include <ginac/ginac.h>

namespace idapbc::expr {

// The determinant of a square matrix of expressions, in rational normal form. The same value
// as GiNaC's determinant; for rational-function entries it is far cheaper, since GiNaC then
// brings a sum of many fractions to a common denominator.
GiNaC::ex determinant(const GiNaC::matrix& m);

}  // namespace idapbc::expr
