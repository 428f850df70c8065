# Two-phase permanent-magnet stepper motor, PCH form in the phase flux linkages (standard
# model, e.g. Bodson, Chiasson, Novotnak & Rekowski, IEEE TCST 1993; Kugi, Non-linear Control
# Based on Physical Models, 2001; restated): x = (psia, psib, th, p), N rotor teeth,
#   ia = (psia - Km cos(N th))/L,  ib = (psib - Km sin(N th))/L,
#   H = (psia - Km cos(N th))^2/(2L) + (psib - Km sin(N th))^2/(2L) + p^2/(2 Jm),
#   torque -H_th = Km N (ib cos(N th) - ia sin(N th)),
#   J = [[0,0,0,0],[0,0,0,0],[0,0,0,1],[0,0,-1,0]],  R = diag(Ra, Ra, 0, b),  g = [e1, e2].
# Design (own): couple the phase fluxes to the momentum along the torque direction,
#   J_d14 = bet sin(N th), J_d24 = -bet cos(N th) (and the skew entries), R_d = R.
# Matching PDEs (g_perp rows e3', e4', SymPy):
#   Ha_p = 0,
#   -bet sin(N th) Ha_psia + bet cos(N th) Ha_psib - Ha_th - b Ha_p
#       = bet (psia sin(N th) - psib cos(N th))/L.
# KNOWN ANSWER (checked with SymPy): 2 invariants  psia + bet cos(N th)/N,  psib + bet sin(N th)/N;
#   particular  H_a = bet (psia cos(N th) + psib sin(N th))/(L N) + bet^2/(L N^2)
#   (the constant is immaterial).
# Equilibrium: th* = thd, p* = 0, zero currents (psia* = Km cos(N thd), psib* = Km sin(N thd)).
# The gradient condition holds and the restricted Hessian is positive at these values
# (SymPy/mpmath): assignable.
name: stepper_motor
title: Permanent-magnet stepper motor, flux-momentum coupling along the torque direction
source: "PM stepper motor model (Bodson et al. 1993; Kugi 2001), PCH form restated; design own"
parameters: {Km: 0.01, N: 50, L: 0.005, Jm: 0.00001, Ra: 2.0, b: 0.0001, bet: 0.05, thd: 0.1}
assume:
  positive: [Km, N, L, Jm, Ra, b, bet, thd]
states: [psia, psib, th, p]
H: "(psia - Km*cos(N*th))^2/(2*L) + (psib - Km*sin(N*th))^2/(2*L) + p^2/(2*Jm)"
J: [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]]
R: [["Ra", 0, 0, 0], [0, "Ra", 0, 0], [0, 0, 0, 0], [0, 0, 0, "b"]]
g: [[1, 0], [0, 1], [0, 0], [0, 0]]
design:
  J_d: [[0, 0, 0, "bet*sin(N*th)"], [0, 0, 0, "-bet*cos(N*th)"], [0, 0, 0, 1], ["-bet*sin(N*th)", "bet*cos(N*th)", -1, 0]]
  R_d: [["Ra", 0, 0, 0], [0, "Ra", 0, 0], [0, 0, 0, 0], [0, 0, 0, "b"]]
  equilibrium: {psia: "Km*cos(N*thd)", psib: "Km*sin(N*thd)", th: "thd", p: 0}
