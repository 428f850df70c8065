# Probe: tan, atan, sqrt and trigonometric coefficients
name: probe_abs
pde:
  variables: [x, y]
  equations:
    - coefficients: ["cos(y)", "sin(y)*x"]
      rhs: "x*tan(y)"
