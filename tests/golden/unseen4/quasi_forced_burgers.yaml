# Quasi-linear: inviscid Burgers equation with a linear (anti-restoring) force,
#   u_t + u u_x = x
# (a standard exercise on characteristics for nonlinear first-order equations; own
# instance). Characteristics: x' = u, u' = x
# (in t), so x^2 - u^2 and (x + u) exp(-t) are constant.
# KNOWN ANSWER (checked with SymPy): 2 integrals in (t, x, u),
#   Phi(x^2 - u^2, (x + u)*exp(-t)) = 0.
name: quasi_forced_burgers
source: "forced inviscid Burgers equation (characteristics exercise type), own instance"
pde:
  variables: [t, x]
  equations:
    - coefficients: ["1", "u"]
      rhs: "x"
