# Undamped pendulum flow x' = y, y' = -k sin(x) as a PDE with a right side:
#   y u_x - k sin(x) u_y = y.
# Invariant: the energy y^2/2 - k cos(x); particular u = x (the rhs equals the x coefficient).
# Known answer: u = x + Phi(y^2/2 - k cos(x)).
name: pendulum_energy
source: "textbook: pendulum energy as a first integral"
parameters: {k: 9.81}
assume:
  positive: [k]
pde:
  variables: [x, y]
  equations:
    - coefficients: ["y", "-k*sin(x)"]
      rhs: "y"
