# Synchronous generator connected to an infinite bus, flux-decay (third-order) model in PCH
# form (the structure used by Galaz, Ortega, Bazanella & Stankovic, "An energy-shaping
# approach to the design of excitation control of synchronous generators", Automatica 2003;
# restated with lumped constants): x = (delta, omega, E) rotor angle, speed deviation,
# transient quadrature EMF; field voltage input.
#   H = M omega^2/2 - Pm delta - b E cos(delta) + a E^2/2,
#   delta' = omega,  M omega' = Pm - D omega - b E sin(delta),  T E' = T rho (b cos(delta) - a E) + u,
#   J = [[0, 1/M, 0], [-1/M, 0, 0], [0, 0, 0]],  R = diag(0, D/M^2, rho),  g = (0, 0, 1/T)'.
# Design (not from the paper): a speed-field interconnection j (J_d23 = -j, J_d32 = j), R_d = R.
# Matching PDEs (derived with SymPy, g_perp rows e1', e2'):
#   (1/M) Ha_omega = 0,
#   -(1/M) Ha_delta - (D/M^2) Ha_omega - j Ha_E = j (a E - b cos(delta)).
# KNOWN ANSWER (checked with SymPy): 1 invariant  E - j M delta;  particular
#   H_a = -j a M delta E + j^2 a M^2 delta^2/2 + j b M sin(delta);
#   H_a = (that) + Phi(E - j M delta).
# Equilibrium: delta* = ds, omega* = 0, E* = Pm/(b sin(ds)) (power balance). grad(H + H_a) is
# parallel to grad(E - j M delta) there, and the Hessian restricted to the kernel of that
# gradient is positive definite at these values (eigenvalues about 0.10 and 1.07, SymPy/mpmath):
# assignable.
name: smib_flux_decay
title: Synchronous generator (flux-decay model), speed-field interconnection
source: "SMIB flux-decay PCH model (Galaz, Ortega, Bazanella, Stankovic, Automatica 2003 structure); design not from the paper"
parameters: {M: 0.1, D: 0.05, Pm: 1.0, b: 1.5, a: 2.0, rho: 0.5, T: 5.0, j: 1.0, ds: 0.8}
assume:
  positive: [M, D, Pm, b, a, rho, T, j, ds]
states: [delta, omega, E]
H: "M*omega^2/2 - Pm*delta - b*E*cos(delta) + a*E^2/2"
J: [[0, "1/M", 0], ["-1/M", 0, 0], [0, 0, 0]]
R: [[0, 0, 0], [0, "D/M^2", 0], [0, 0, "rho"]]
g: [[0], [0], ["1/T"]]
design:
  J_d: [[0, "1/M", 0], ["-1/M", 0, "-j"], [0, "j", 0]]
  R_d: [[0, 0, 0], [0, "D/M^2", 0], [0, 0, "rho"]]
  equilibrium: {delta: "ds", omega: 0, E: "Pm/(b*sin(ds))"}
