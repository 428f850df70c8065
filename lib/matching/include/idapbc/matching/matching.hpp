// The matching stage: a checked model -> the first-order PDEs to solve.
//
// PCH (the paper's eq. 3):  g_perp (J_d - R_d) grad H_a = g_perp ((J - R) - (J_d - R_d)) grad H.
// Mechanical, potential energy (eq. 5a):  G_perp M_d M^-1 grad V_d = G_perp grad V.
// pde: the equations as given.
// g_perp is a full-rank left annihilator computed symbolically; each row is
// cleared of denominators and common factors.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "idapbc/model/model.hpp"

namespace idapbc::matching {

// sum_i coefficients[i] * d(unknown)/d(variables[i]) = rhs
struct Pde {
  GiNaC::symbol unknown;
  std::vector<GiNaC::symbol> variables;
  std::vector<GiNaC::ex> coefficients;
  GiNaC::ex rhs;
  std::string origin;  // which row it comes from, for people
};

struct Matching {
  model::Model model;
  GiNaC::symbol unknown;      // H_a, V_d, or the pde's unknown
  GiNaC::matrix annihilator;  // g_perp or G_perp (0 rows for kind pde)
  std::vector<Pde> pdes;
};

// Rows spanning the left null space of `g` (v g = 0), each cleared of
// denominators and common factors. Gauss-Jordan elimination over the field
// of rational functions of the entries.
GiNaC::matrix left_annihilator(const GiNaC::matrix& g);

// The same rows as left_annihilator's, for larger matrices without the elimination's growing
// fractions: the pivot structure comes from g's values at a point (calls of unknown functions
// standing for independent values, as the elimination treats them as symbols), and for each
// free column f the null vector of [S | g_f] (S: the pivot rows at the pivot columns) from its
// signed maximal minors, polynomials in g's entries. That is the elimination's vector (1 at f,
// 0 at the other free columns) up to a factor: the factors of det S that divide every minor
// are divided out, and clean_row leaves both primitive with the same canonical sign. Each
// vector is proved to annihilate g formally (sines and cosines as independent symbols: one
// that does so only by sin^2 + cos^2 = 1 comes from other pivot rows than the elimination's);
// a small matrix (under 24 entries), and anything unexpected, goes to left_annihilator.
GiNaC::matrix left_annihilator_by_minors(const GiNaC::matrix& g);

Matching derive_matching(const model::Model& model);

}  // namespace idapbc::matching
