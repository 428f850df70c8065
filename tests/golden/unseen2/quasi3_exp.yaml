# Quasi-linear in three variables: u u_x + u u_y + u_z = u.
# Characteristics in (x, y, z, u): du/dz = u -> u exp(-z); dx = dy -> x - y;
# dx/dz = u = du/dz -> x - u. Known answer Phi(x - y, x - u, u*exp(-z)) = 0, 3 invariants.
name: quasi3_exp
source: "own construction (quasi-linear, three variables)"
pde:
  variables: [x, y, z]
  equations:
    - coefficients: ["u", "u", "1"]
      rhs: "u"
