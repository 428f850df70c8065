# PVTOL with input coupling eps (Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 50(12), 2005): q = (x, y, theta),
# M = I, V = g y. Design (a simplification of the paper's, see NOTES.md): M_d13 = k1 cos, M_d23 = k1 sin,
# M_d11 = M_d22 = k3 chosen; m33 and m12 unknown (m12 is taken constant by the KE stage).
name: pvtol
title: PVTOL with input coupling (IDA-PBC, unknown entries of M_d)
source: "Acosta, Ortega, Astolfi, Mahindrakar, IEEE TAC 50(12), 2005"
parameters: {eps: 0.1, g: 9.81, k1: 0.5, k3: 1}
assume: {positive: [g, eps]}
unknowns: {m12: [q3], m33: [q3]}
mechanical:
  q: [q1, q2, q3]
  M: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  V: "g*q2"
  G: [["-sin(q3)", "eps*cos(q3)"], ["cos(q3)", "eps*sin(q3)"], [0, 1]]
design:
  M_d: [[k3, "m12(q3)", "k1*cos(q3)"], ["m12(q3)", k3, "k1*sin(q3)"], ["k1*cos(q3)", "k1*sin(q3)", "m33(q3)"]]
  equilibrium: {q1: 0, q2: 0, q3: 0}
expect: {status: solved, assignable: true}
