# Method 4 with trigonometric atoms: a rolling disc; invariants theta-free combinations of x, y, cos, sin.
name: own_trig_ansatz
source: "idapbc: own case for method 4 (trigonometric atoms)"
parameters: {r: 0.5}
pde:
  variables: [x, y, theta, phi]
  equations:
    - coefficients: ["r*cos(theta)", "r*sin(theta)", "0", "1"]
      rhs: "r*cos(theta)"
expect: {status: solved, invariants: 3}
