// Small dense matrices of doubles (internal to the control stage): what the equilibrium's
// numeric checks and the design search share.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace idapbc::control::detail {

using Dense = std::vector<std::vector<double>>;

// The largest |entry|, at least 1.
double scale_of(const Dense& m);
// An orthonormal basis of the kernel of `rows` (k x n), by Gram-Schmidt.
Dense kernel(const Dense& rows, std::size_t n);
// Z' B Z for the rows of Z.
Dense restrict_to(const Dense& B, const Dense& Z);
// Every entry as a number at the values, or nullopt.
std::optional<Dense> numeric(const std::vector<std::vector<GiNaC::ex>>& m, const GiNaC::exmap& values);
// v with `digits` significant decimal digits, as an exact rational.
GiNaC::numeric decimal(double v, int digits);
// A parameter's value as an exact rational (a float through its 15-digit decimal).
GiNaC::numeric exact(const GiNaC::numeric& v);
// The Hessian of f in x, symbolic.
std::vector<std::vector<GiNaC::ex>> hessian(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& x);

}  // namespace idapbc::control::detail
