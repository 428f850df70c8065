// The Pfaffian stage: each PDE sum_i P_i du/dx_i = R as its characteristic
// system dx_1/P_1 = ... = dx_n/P_n = du/R (Sneddon, Elements of PDEs,
// ch. 2, sec. 3, Theorem 3; the paper's Theorem).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "idapbc/matching/matching.hpp"

namespace idapbc::pfaffian {

// A combination sum_i lambda_i dx_i (+ lambda_u du) of the ratios and the
// value of its curl test X . curl X; filled in by the solver.
struct Combination {
  std::vector<GiNaC::ex> multipliers;
  GiNaC::ex curl_test;
  std::string use;  // "invariant", "particular"
};

struct System {
  std::vector<GiNaC::symbol> differentials;  // x_1..x_n, then the unknown
  std::vector<GiNaC::ex> denominators;       // P_1..P_n, then R
  std::vector<Combination> combinations;
};

struct Pfaffian {
  matching::Matching matching;
  std::vector<System> systems;  // one per PDE
};

System characteristic_system(const matching::Pde& pde);

Pfaffian derive_pfaffian(const matching::Matching& m);

// X . curl X for a Pfaffian form X . dx in three variables (the
// integrability condition of X . dx = 0; Sneddon ch. 1, sec. 5).
GiNaC::ex curl_test(const std::vector<GiNaC::ex>& X, const std::vector<GiNaC::symbol>& x);

}  // namespace idapbc::pfaffian
