// Code emitters: the feedback law u(x) (and H_d) as a C, Python (NumPy) or
// MATLAB/Octave function, common subexpressions computed once.
//
//   C:      void NAME_u(const double *x, const double *p, double *u);
//           double NAME_H_d(const double *x, const double *p);
//   Python: NAME_u(x, p) -> numpy array; NAME_H_d(x, p) -> float
//   MATLAB: [u, H_d] = NAME_u(x, p)   (file NAME_u.m)
//
// x holds the states (mechanical: q then p), p the parameters, both in the
// spec's order (a comment block lists them, with the spec's values).
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "idapbc/control/control.hpp"

namespace idapbc::emit {

enum class Language { c, python, matlab };

// The chosen controller (Controller::chosen must be set) as source code.
std::string controller_code(const solution::Solution& s, const control::Controller& c, Language language);

// A valid function-name stem from the spec's name: [A-Za-z_][A-Za-z0-9_]*.
std::string identifier(const std::string& name);

}  // namespace idapbc::emit
