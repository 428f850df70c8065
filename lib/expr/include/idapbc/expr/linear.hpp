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

// The inverse of a square matrix of expressions: the adjugate of the cleared (polynomial) rows
// over their determinant, entry by entry, not brought to normal form (the caller's one normal
// form per entry does it; GiNaC's inverse takes one at every elimination step). GiNaC's inverse
// beyond 4 x 4, and for a singular matrix (its error).
GiNaC::matrix inverse(const GiNaC::matrix& m);

}  // namespace idapbc::expr
