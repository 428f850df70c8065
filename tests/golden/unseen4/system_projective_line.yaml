# A compatible system of two equations in one unknown, four variables, whose Lie closure is
# larger than the system: the translations T and the special projective transformations K of
# the line acting on four points (Lie's projective group; the cross-ratio as its only
# invariant, e.g. Olver, Applications of Lie Groups to Differential Equations, ch. 2;
# restated):
#   u_x1 + u_x2 + u_x3 + u_x4 = 0,
#   x1^2 u_x1 + x2^2 u_x2 + x3^2 u_x3 + x4^2 u_x4 = x1 + x2 + x3 + x4.
# [T, K] = 2 D with the Euler operator D = sum x_i d/dx_i, so the closure {T, K, D} has rank
# 3 and there is 4 - 3 = 1 invariant (not 4 - 2 = 2). Compatibility: the closure forces
# D u = (T(x1 + ... + x4) - K(0))/2 = 2, which log((x1 - x2)(x3 - x4)) satisfies.
# KNOWN ANSWER (checked with SymPy; x1 > x2, x3 > x4): 1 invariant, the cross-ratio
#   (x1 - x3)(x2 - x4)/((x1 - x4)(x2 - x3));  particular  log(x1 - x2) + log(x3 - x4);
#   u = log(x1 - x2) + log(x3 - x4) + Phi(cross-ratio).
name: system_projective_line
source: "projective group of the line, cross-ratio (Lie; Olver ch. 2), restated"
pde:
  variables: [x1, x2, x3, x4]
  equations:
    - coefficients: ["1", "1", "1", "1"]
      rhs: "0"
    - coefficients: ["x1^2", "x2^2", "x3^2", "x4^2"]
      rhs: "x1 + x2 + x3 + x4"
