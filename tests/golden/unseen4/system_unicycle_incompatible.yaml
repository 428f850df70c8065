# An INCOMPATIBLE system of two equations in one unknown, three variables: the unicycle's
# driving and turning fields (nonholonomic kinematics; bracket-generating, e.g. Murray, Li &
# Sastry, A Mathematical Introduction to Robotic Manipulation, ch. 7; own right-hand sides):
#   cos(th) u_x + sin(th) u_y = x cos(th) + y sin(th),
#   u_th = x.
# X1 = cos th d_x + sin th d_y, X2 = d_th, Y = [X2, X1] = -sin th d_x + cos th d_y,
# [X2, Y] = -X1: the closure has full rank 3 (no invariant, u would be fixed up to a
# constant). A solution would need Y u = X2 f1 - X1 f2 = -x sin th + y cos th - cos th, and
# then -X1 u = X2(Y u) - Y(X2 u) = -x cos th - y sin th + 2 sin th, i.e.
# X1 u = x cos th + y sin th - 2 sin th, which contradicts the first equation.
# (Directly: u_th = x gives u = x th + w(x, y), and the th cos th term cannot cancel.)
# KNOWN ANSWER (checked with SymPy): incompatible, obstruction proportional to sin(th).
# (With u_th = 1 instead the system would be compatible: u = th + (x^2 + y^2)/2.)
name: system_unicycle_incompatible
source: "unicycle kinematic fields (Murray, Li & Sastry ch. 7); right-hand sides own"
pde:
  variables: [x, y, th]
  equations:
    - coefficients: ["cos(th)", "sin(th)", "0"]
      rhs: "x*cos(th) + y*sin(th)"
    - coefficients: ["0", "0", "1"]
      rhs: "x"
