# Probe: three operators in 4 variables, rotation generators in (x,y,z) plus w: closure rank 2
# on the generic orbit (spheres), so 2 invariants: x^2+y^2+z^2 and w.
name: probe_three_ops
pde:
  variables: [x, y, z, w]
  equations:
    - coefficients: ["-y", "x", "0", "0"]
      rhs: "0"
    - coefficients: ["0", "-z", "y", "0"]
      rhs: "0"
    - coefficients: ["-z", "0", "x", "0"]
      rhs: "0"
