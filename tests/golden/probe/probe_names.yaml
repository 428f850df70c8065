# Probe: parameter names that have SymPy meanings (I, E, S, N, beta, gamma, lambda) and Pi.
name: probe_names
parameters: {I: 1.5, E: 2, S: 0.7, N: 3, beta: 1.2, gamma: 0.4, lambda: 2.5}
pde:
  variables: [x, y]
  unknown: u
  equations:
    - coefficients: ["I*x", "E*y + beta"]
      rhs: "gamma*x^N + S*sin(Pi*x) + lambda"
