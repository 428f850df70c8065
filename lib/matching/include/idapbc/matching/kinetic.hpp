// Kinetic-energy matching of underactuated mechanical systems (the paper's
// eq. 4a; Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 2005):
//   G_perp { grad_q(p' M^-1 p) - M_d M^-1 grad_q(p' M_d^-1 p) + 2 J_2 M_d^-1 p } = 0  for all p,
// with J_2 skew-symmetric and linear in p, J_2[i][j] = sum_l alpha_ijl(q) p_l. It is
// written in p~ = M_d^-1 p, which needs no inverse of M_d (see kinetic.cpp). The
// coefficients of the monomials p~_a p~_b give linear equations A alpha = b; the
// rows w of the left null space of A give the conditions w b = 0, free of
// J_2: first-order PDEs in the unknown entries of M_d.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "idapbc/model/model.hpp"

namespace idapbc::matching {

struct Kinetic {
  std::vector<GiNaC::ex> conditions;  // each = 0; contain unknown functions and derivatives
  GiNaC::matrix A;                    // A alpha = b
  GiNaC::matrix b;
  std::vector<GiNaC::symbol> alpha;   // J_2 parameters
  GiNaC::matrix J2;                   // in terms of alpha and p
  GiNaC::matrix E;                    // the J_2-free part of G_perp {...} in p~
  GiNaC::matrix G_perp;
  GiNaC::matrix M_d;
  std::vector<GiNaC::symbol> p;       // p~ = M_d^-1 p in E; p in J2
};

// The kinetic-energy matching equations for M_d (possibly with unknowns).
Kinetic kinetic_matching(const model::Model& m);

// J_2 for a solved M_d: a particular solution of A alpha = b (free alphas 0),
// or nullopt when there is none. `free` (when given) receives the alphas left free.
std::optional<GiNaC::matrix> solve_J2(const Kinetic& k, const GiNaC::exmap& substitution,
                                      std::vector<GiNaC::symbol>* free = nullptr);

// True if the matching expression vanishes identically (all p) with the
// substitution and J_2 = J.
bool kinetic_holds(const Kinetic& k, const GiNaC::exmap& substitution, const GiNaC::matrix& J);

}  // namespace idapbc::matching
