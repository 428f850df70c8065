# Lagrange with trigonometric coefficients: p tan(x) + q tan(y) = tan(z)
# (classic textbook exercise). dx/tan x = dy/tan y gives log sin x - log sin y = const;
# known answer Phi(sin(x)/sin(y), sin(y)/sin(z)) = 0.
name: lagrange_tan
source: "classic textbook exercise (Lagrange's method, trigonometric)"
pde:
  variables: [x, y]
  unknown: z
  equations:
    - coefficients: ["tan(x)", "tan(y)"]
      rhs: "tan(z)"
