# Isothermal continuous stirred-tank reactor with the second-order reaction 2A -> B (rate
# k cA^2), constant dilution rate D, the inlet concentration of A as the input (standard CSTR
# mass balances, e.g. Levenspiel, Chemical Reaction Engineering, ch. 5; PCH form with a
# quadratic storage function in the spirit of Hangos, Bokor & Szederkenyi, "Hamiltonian view
# on process systems", AIChE J. 2001; own restatement):
#   cA' = -2 k cA^2 - D cA + D cAin,   cB' = k cA^2 - D cB,
#   H = (cA^2 + cB^2)/2,  J = [[0, -k cA/2], [k cA/2, 0]],
#   R = [[2 k cA + D, -k cA/2], [-k cA/2, D]] (positive semidefinite where
#   (2 k cA + D) D >= k^2 cA^2/4, e.g. near the equilibrium below),  g = (D, 0)'.
# Design (own): J_d = [[0, -j], [j, 0]] with a constant j, R_d = R.
# Matching PDE (g_perp = e2', SymPy):
#   (j + k cA/2) Ha_cA - D Ha_cB = cA (k cA - 2 j)/2.
# KNOWN ANSWER (checked with SymPy; cA > 0): 1 invariant  cB + (2 D/k) log(j + k cA/2)
#   (a logarithmic first integral); particular
#   H_a = cA^2/2 - 4 j cA/k + (8 j^2/k^2) log(k cA + 2 j).
# Equilibrium: cA* = cAs, cB* = k cAs^2/D (cAin* = cAs + 2 k cAs^2/D). Gradient condition
# holds, restricted Hessian positive at these values (SymPy/mpmath): assignable.
name: cstr_dimerization
title: Isothermal CSTR with 2A -> B, constant extra interconnection
source: "isothermal CSTR mass balances (Levenspiel ch. 5); PCH form (Hangos et al. 2001 spirit) and design own"
parameters: {k: 0.5, D: 1.0, j: 0.3, cAs: 1.0}
assume:
  positive: [k, D, j, cAs]
states: [cA, cB]
H: "(cA^2 + cB^2)/2"
J: [[0, "-k*cA/2"], ["k*cA/2", 0]]
R: [["2*k*cA + D", "-k*cA/2"], ["-k*cA/2", "D"]]
g: [["D"], [0]]
design:
  J_d: [[0, "-j"], ["j", 0]]
  R_d: [["2*k*cA + D", "-k*cA/2"], ["-k*cA/2", "D"]]
  equilibrium: {cA: "cAs", cB: "k*cAs^2/D"}
