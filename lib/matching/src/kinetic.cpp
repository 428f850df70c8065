// Kinetic-energy matching (see kinetic.hpp).
#include "idapbc/matching/kinetic.hpp"

#include <array>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/matching/matching.hpp"

namespace idapbc::matching {

namespace {

using GiNaC::ex;

GiNaC::matrix grad(const ex& f, const std::vector<GiNaC::symbol>& q) {
  GiNaC::matrix g(static_cast<unsigned>(q.size()), 1);
  for (unsigned i = 0; i < q.size(); ++i) g(i, 0) = f.diff(q[i]);
  return g;
}

ex quadratic(const GiNaC::matrix& W, const std::vector<GiNaC::symbol>& p) {
  ex s = 0;
  for (unsigned i = 0; i < p.size(); ++i)
    for (unsigned j = 0; j < p.size(); ++j) s += p[i] * W(i, j) * p[j];
  return s;
}

GiNaC::matrix normal_matrix(const GiNaC::matrix& m) {
  GiNaC::matrix r(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = GiNaC::normal(m(i, j));
  return r;
}

}  // namespace

Kinetic kinetic_matching(const model::Model& m) {
  Kinetic k;
  const auto& q = m.coordinates;
  const auto& p = m.spec.p;
  const unsigned n = static_cast<unsigned>(q.size());
  GiNaC::matrix Minv = normal_matrix(m.M.inverse());
  GiNaC::matrix Mdinv = normal_matrix(m.M_d.inverse());
  // J_2 skew, linear in p.
  k.J2 = GiNaC::matrix(n, n);
  // alpha index -> (i, j, l): J2(i, j) = -J2(j, i) has the term alpha p_l.
  std::vector<std::array<unsigned, 3>> where;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i + 1; j < n; ++j) {
      ex e = 0;
      for (unsigned l = 0; l < n; ++l) {
        GiNaC::symbol a("alpha" + std::to_string(i + 1) + std::to_string(j + 1) + "_" + std::to_string(l + 1));
        k.alpha.push_back(a);
        where.push_back({i, j, l});
        e += a * p[l];
      }
      k.J2(i, j) = e;
      k.J2(j, i) = -e;
    }
  GiNaC::matrix pv(n, 1);
  for (unsigned i = 0; i < n; ++i) pv(i, 0) = p[i];
  GiNaC::matrix inner = grad(quadratic(Minv, p), q)
                            .sub(m.Md_Minv.mul(grad(quadratic(Mdinv, p), q)))
                            .add(k.J2.mul(Mdinv).mul(pv).mul_scalar(2));
  GiNaC::matrix gp = left_annihilator(m.G);
  GiNaC::matrix E = gp.mul(inner);
  k.E = E;
  k.p = p;
  // Coefficients of p_a p_b, read off without p: the matching expression is a
  // quadratic form in p, so each coefficient is built from the entries directly
  // (a normal form over all of p at once is far more expensive). The row's
  // equations are cleared of the common denominator (the lcm of the
  // coefficients' denominators, that of the whole row's normal form).
  const unsigned na = static_cast<unsigned>(k.alpha.size());
  struct Coef {
    std::vector<ex> A;  // per alpha
    ex rest;            // alpha-free part
  };
  std::vector<std::vector<ex>> eqA;
  std::vector<ex> eqb;
  for (unsigned r = 0; r < E.rows(); ++r) {
    std::vector<Coef> cs;
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = a; b < n; ++b) {
        Coef c;
        // grad(p' W p) -> coefficient of p_a p_b: d/dq (W_ab + W_ba), or W_aa.
        auto quad_coef = [&](const GiNaC::matrix& W, unsigned i) {
          ex w = a == b ? W(a, a) : W(a, b) + W(b, a);
          return w.diff(q[i]);
        };
        ex rest = 0;
        for (unsigned i = 0; i < n; ++i) {
          if (gp(r, i).is_zero()) continue;
          ex t = quad_coef(Minv, i);
          for (unsigned j = 0; j < n; ++j)
            if (!m.Md_Minv(i, j).is_zero()) t -= m.Md_Minv(i, j) * quad_coef(Mdinv, j);
          rest += gp(r, i) * t;
        }
        c.rest = GiNaC::normal(rest);
        // 2 J2 Mdinv p: alpha (i, j, l) puts alpha p_l (Mdinv p)_j in row i and
        // -alpha p_l (Mdinv p)_i in row j; p_l (Mdinv p)_x has the coefficient
        // [l = a] Mdinv_xb + [a != b][l = b] Mdinv_xa at p_a p_b.
        auto pm = [&](unsigned x, unsigned l) {
          ex v = 0;
          if (l == a) v += Mdinv(x, b);
          if (a != b && l == b) v += Mdinv(x, a);
          return v;
        };
        for (unsigned idx = 0; idx < na; ++idx) {
          const auto [i, j, l] = where[idx];
          c.A.push_back(GiNaC::normal(2 * (gp(r, i) * pm(j, l) - gp(r, j) * pm(i, l))));
        }
        cs.push_back(std::move(c));
      }
    // The common denominator of the row (as numer(normal(row)) would clear it).
    GiNaC::exmap repl;
    GiNaC::ex l = 1;
    auto den_of = [&](const ex& e) { return e.to_rational(repl).denom(); };
    for (const auto& c : cs) {
      if (!c.rest.is_zero()) l = GiNaC::lcm(l, den_of(c.rest));
      for (const auto& x : c.A)
        if (!x.is_zero()) l = GiNaC::lcm(l, den_of(x));
    }
    const ex L = l.subs(repl, GiNaC::subs_options::no_pattern);
    auto scaled = [&](const ex& e) { return e.is_zero() ? e : GiNaC::normal(e * L); };
    for (const auto& c : cs) {
      bool zero = c.rest.is_zero();
      for (const auto& x : c.A) zero = zero && x.is_zero();
      if (zero) continue;
      std::vector<ex> row;
      for (const auto& x : c.A) row.push_back(scaled(x));
      eqA.push_back(std::move(row));
      eqb.push_back(scaled(-c.rest));
    }
  }
  k.A = GiNaC::matrix(static_cast<unsigned>(eqb.size()), std::max(na, 1u));
  k.b = GiNaC::matrix(static_cast<unsigned>(eqb.size()), 1);
  for (unsigned r = 0; r < eqb.size(); ++r) {
    for (unsigned l = 0; l < na; ++l) k.A(r, l) = eqA[r][l];
    k.b(r, 0) = eqb[r];
  }
  if (eqb.empty()) return k;
  GiNaC::matrix w = na > 0 ? left_annihilator(k.A)
                           : GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(static_cast<unsigned>(eqb.size())));
  for (unsigned r = 0; r < w.rows(); ++r) {
    ex c = 0;
    for (unsigned i = 0; i < w.cols(); ++i) c += w(r, i) * k.b(i, 0);
    c = GiNaC::normal(c);
    if (!expr::vanishes(c)) k.conditions.push_back(c.numer());
  }
  return k;
}

std::optional<GiNaC::matrix> solve_J2(const Kinetic& k, const GiNaC::exmap& substitution) {
  // Gauss-Jordan elimination on [A | b] with the substitution, in the order of
  // the alphas: the pivot columns are the first independent ones and the free
  // alphas are 0 (the particular solution lsolve gives). Pivots are tested
  // with zero_evidence (a nonzero is rejected numerically first) and the
  // smallest nonzero entry of the column is taken.
  const unsigned na = static_cast<unsigned>(k.alpha.size());
  std::vector<std::vector<ex>> rows;
  for (unsigned r = 0; r < k.A.rows(); ++r) {
    std::vector<ex> row;
    bool zero = true;
    for (unsigned l = 0; l < na; ++l) {
      row.push_back(GiNaC::normal(k.A(r, l).subs(substitution, GiNaC::subs_options::no_pattern)));
      zero = zero && row.back().is_zero();
    }
    row.push_back(GiNaC::normal(k.b(r, 0).subs(substitution, GiNaC::subs_options::no_pattern)));
    zero = zero && row.back().is_zero();
    if (!zero) rows.push_back(std::move(row));
  }
  GiNaC::exmap sol;
  for (const auto& a : k.alpha) sol[a] = 0;
  std::size_t rank = 0;
  std::vector<unsigned> pivots;
  for (unsigned c = 0; c < na && rank < rows.size(); ++c) {
    int best = -1;
    std::size_t best_size = 0;
    for (std::size_t r = rank; r < rows.size(); ++r) {
      if (rows[r][c].is_zero()) continue;
      if (!expr::vanishes(rows[r][c])) {
        const std::size_t sz = expr::tree_size(rows[r][c]);
        if (best < 0 || sz < best_size) {
          best = static_cast<int>(r);
          best_size = sz;
        }
      } else {
        rows[r][c] = 0;
      }
    }
    if (best < 0) continue;
    std::swap(rows[rank], rows[static_cast<std::size_t>(best)]);
    const ex piv = rows[rank][c];
    rows[rank][c] = 1;
    for (unsigned j = c + 1; j <= na; ++j)
      if (!rows[rank][j].is_zero()) rows[rank][j] = GiNaC::normal(rows[rank][j] / piv);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (r == rank || rows[r][c].is_zero()) continue;
      const ex f = rows[r][c];
      rows[r][c] = 0;
      for (unsigned j = c + 1; j <= na; ++j)
        if (!rows[rank][j].is_zero()) rows[r][j] = GiNaC::normal(rows[r][j] - f * rows[rank][j]);
    }
    pivots.push_back(c);
    ++rank;
  }
  // Rows without a pivot must read 0 = 0.
  for (std::size_t r = rank; r < rows.size(); ++r)
    for (unsigned j = 0; j <= na; ++j)
      if (!rows[r][j].is_zero() && !expr::vanishes(rows[r][j])) return std::nullopt;
  // Pivot rows: alpha_c + sum_free (...) alpha_free = b, with the free alphas 0.
  for (std::size_t r = 0; r < rank; ++r) sol[k.alpha[pivots[r]]] = rows[r][na];
  GiNaC::matrix J = GiNaC::ex_to<GiNaC::matrix>(GiNaC::ex(k.J2).subs(sol, GiNaC::subs_options::no_pattern));
  for (unsigned i = 0; i < J.rows(); ++i)
    for (unsigned j = 0; j < J.cols(); ++j) J(i, j) = GiNaC::normal(J(i, j));
  return J;
}

bool kinetic_holds(const Kinetic& k, const GiNaC::exmap& substitution, const GiNaC::matrix& J) {
  // E is linear in alpha through J2: read the alphas off J's coefficients of p.
  GiNaC::exmap alpha;
  try {
    // J2(i,j) = sum_l alpha p_l: match coefficients of each p_l.
    for (unsigned i = 0, idx = 0; i < J.rows(); ++i)
      for (unsigned j = i + 1; j < J.cols(); ++j)
        for (unsigned l = 0; l < J.rows(); ++l, ++idx) {
          ex pl = k.J2(i, j).coeff(k.alpha[idx], 1);
          alpha[k.alpha[idx]] = GiNaC::normal(J(i, j).expand().coeff(pl, 1));
        }
  } catch (const std::exception&) {
    return false;
  }
  // E vanishes for all p iff its value and gradient at p = 0 and all its second
  // derivatives in p do (then it is affine in p with value and slope 0); the
  // pieces are free of p (E is a quadratic form) and much cheaper to normalize.
  const auto& p = k.p;
  GiNaC::exmap pzero;
  for (const auto& s : p) pzero[s] = 0;
  for (unsigned r = 0; r < k.E.rows(); ++r) {
    ex e = k.E(r, 0).subs(substitution, GiNaC::subs_options::no_pattern).subs(alpha, GiNaC::subs_options::no_pattern);
    if (!expr::vanishes(e.subs(pzero, GiNaC::subs_options::no_pattern))) return false;
    for (std::size_t a = 0; a < p.size(); ++a) {
      const ex da = e.diff(p[a]);
      if (!expr::vanishes(da.subs(pzero, GiNaC::subs_options::no_pattern))) return false;
      for (std::size_t b = a; b < p.size(); ++b)
        if (!expr::vanishes(da.diff(p[b]))) return false;
    }
  }
  return true;
}

}  // namespace idapbc::matching
