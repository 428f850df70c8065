# A raw linear PDE in three variables with trigonometric and exponential
# coefficients, and a quasi-linear one.
name: pde_three
parameters: {k: 2}
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["exp(y)/x", "sin(z)", "k*x*y"]
      rhs: "x^2/(1 + y^2)"
