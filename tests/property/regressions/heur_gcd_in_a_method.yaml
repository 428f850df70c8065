# Found by tests/property (seed 1, problem 225): in about 1 run in 8 (GiNaC's term order
# depends on the run) GiNaC::normal threw "heur_gcd: not an integer polynomial" inside the
# direct integration of the particular solution: internal error, exit 4. Now a method that GiNaC
# gives up inside finds nothing and the next is tried.
name: heur_gcd_in_a_method
source: "tests/property regression"
parameters: {a: 0.5}
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["-2*a*x1^2*cos(x4) - 6*x1*x2*cos(x4) + 2*x1*x3*cos(x4)", "-2*a*x1*x2*cos(x4)", "-6*a*x1*x2*cos(x4)", "3*a*x1*x2"]
      rhs: "(6*a^2*x1^2*x2*x3^a*x3^(-a - 1)*cos(x4) - 2*a*x1^2*cos(x4) - 6*x1*x2*cos(x4) + 2*x1*x3^a*x3^(1 - a)*cos(x4))/x3^a"
