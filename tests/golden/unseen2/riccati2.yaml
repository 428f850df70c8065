# Linear homogeneous in two variables whose characteristic ODE is a Riccati equation:
#   u_x + (2/x^2 - y^2) u_y = 0,  dy/dx = 2/x^2 - y^2.
# y = 2/x is a particular solution, the substitution y = 2/x + 1/v gives v' = 4v/x + 1,
# v = C x^4 - x/3. Known answer u = Phi((x*y + 1)/(x^3*(x*y - 2))) (checked with SymPy).
name: riccati2
source: "textbook Riccati ODE y' = -y^2 + 2/x^2 (known particular solution 2/x)"
pde:
  variables: [x, y]
  equations:
    - coefficients: ["1", "2/x^2 - y^2"]
      rhs: "0"
