# Probe: sqrt in coefficients; sqrt(x) u_x + sqrt(y) u_y = 1; invariant sqrt(x) - sqrt(y), u_p = 2 sqrt(x).
name: probe_sqrt_coeff
pde:
  variables: [x, y]
  equations:
    - coefficients: ["sqrt(x)", "sqrt(y)"]
      rhs: "1"
