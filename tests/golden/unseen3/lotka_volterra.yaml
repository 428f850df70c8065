# First integral of the Lotka-Volterra predator-prey system
#   x' = x (a - b y),  y' = y (c x - d)  as a linear homogeneous PDE:
#   x (a - b y) u_x + y (c x - d) u_y = 0   (x, y > 0).
# Known answer (SymPy): u = Phi(c x - d log(x) + b y - a log(y)).
name: lotka_volterra
source: "textbook: Lotka-Volterra conserved quantity"
parameters: {a: 1.0, b: 0.5, c: 0.2, d: 0.8}
assume:
  positive: [a, b, c, d]
pde:
  variables: [x, y]
  equations:
    - coefficients: ["x*(a - b*y)", "y*(c*x - d)"]
      rhs: "0"
