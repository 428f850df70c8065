# Found by the blind set tests/golden/unseen4 (consecutive_reactions): in about 1 run in 4
# (GiNaC's term order depends on the run) GiNaC::collect_common_factors recursed without end
# on an invariant with the symbolic power a^(-k2/k1) next to exp(-k2 log(a)/k1), inside the
# cosmetic tidying of the invariants: a stack overflow, signal 11. The tidying now leaves such
# expressions' common factors alone. tests/golden/repeat.py runs it 12 times.
name: collect_common_factors_recursion
source: "tests/golden/unseen4 regression (consecutive_reactions)"
parameters: {k1: 1.0, k2: 0.4}
assume:
  positive: [k1, k2]
pde:
  variables: [t, a, b, c]
  equations:
    - coefficients: ["1", "-k1*a", "k1*a - k2*b", "k2*b"]
      rhs: "b"
