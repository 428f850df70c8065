# Linear, three variables, trigonometric coefficients:
#   u_x + cos(x) u_y - z sin(x) u_z = sin(x).
# Characteristics: y - sin(x), z*exp(-cos(x)); particular -cos(x).
# Known answer u = -cos(x) + Phi(y - sin(x), z*exp(-cos(x))).
name: trig3
source: "own construction (characteristics integrate separately)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["1", "cos(x)", "-z*sin(x)"]
      rhs: "sin(x)"
