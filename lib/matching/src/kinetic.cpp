// Kinetic-energy matching (see kinetic.hpp).
#include "idapbc/matching/kinetic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/factor.hpp"
#include "idapbc/expr/linear.hpp"
#include "idapbc/expr/zero_rows.hpp"
#include "idapbc/matching/matching.hpp"

namespace idapbc::matching {

namespace {

using GiNaC::ex;

ex quadratic(const GiNaC::matrix& W, const std::vector<GiNaC::symbol>& p) {
  ex s = 0;
  for (unsigned i = 0; i < p.size(); ++i)
    for (unsigned j = 0; j < p.size(); ++j) s += p[i] * W(i, j) * p[j];
  return s;
}

}  // namespace

Kinetic kinetic_matching(const model::Model& m) {
  // With p = M_d p~ (M_d is nonsingular wherever it is admissible), E vanishes for all p iff
  //   E~(p~) = G_perp { -(B p~)' dM/dq_i (B p~) + M_d M^-1 [p~' dM_d/dq_j p~]_j
  //                     + 2 J_2(M_d p~) p~ } = 0  for all p~,   B = M^-1 M_d = (M_d M^-1)',
  // since d/dq(p' X^-1 p) = -p' X^-1 dX/dq X^-1 p.  No inverse of M_d (which carries the
  // unknowns) is ever formed, so the coefficients stay polynomial in its entries.
  Kinetic k;
  const auto& q = m.coordinates;
  const auto& p = m.spec.p;  // standing for p~ from here on
  const unsigned n = static_cast<unsigned>(q.size());
  const GiNaC::matrix B = m.Md_Minv.transpose();
  std::vector<GiNaC::matrix> BdMB, dMd;  // B' dM/dq_i B and dM_d/dq_i
  for (unsigned i = 0; i < n; ++i) {
    GiNaC::matrix dM(n, n), dX(n, n);
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = 0; b < n; ++b) {
        dM(a, b) = m.M(a, b).diff(q[i]);
        dX(a, b) = m.M_d(a, b).diff(q[i]);
      }
    BdMB.push_back(B.transpose().mul(dM).mul(B));
    dMd.push_back(dX);
  }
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
  const GiNaC::matrix gp = left_annihilator(m.G);
  // The J_2-free part of E~, kept for the verification (kinetic_holds).
  GiNaC::matrix pv(n, 1);
  for (unsigned i = 0; i < n; ++i) pv(i, 0) = p[i];
  GiNaC::matrix inner0(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    ex t = -quadratic(BdMB[i], p);
    for (unsigned j = 0; j < n; ++j)
      if (!m.Md_Minv(i, j).is_zero()) t += m.Md_Minv(i, j) * quadratic(dMd[j], p);
    inner0(i, 0) = t;
  }
  k.E = gp.mul(inner0);
  k.G_perp = gp;
  k.M_d = m.M_d;
  k.p = p;
  // Coefficients of p~_a p~_b, read off the entries directly (a normal form over all of p~
  // at once is far more expensive). The row's equations are cleared of the common
  // denominator (the lcm of the coefficients' denominators).
  const unsigned na = static_cast<unsigned>(k.alpha.size());
  struct Coef {
    std::vector<ex> A;  // per alpha
    ex rest;            // alpha-free part
  };
  std::vector<std::vector<ex>> eqA;
  std::vector<ex> eqb;
  for (unsigned r = 0; r < gp.rows(); ++r) {
    std::vector<Coef> cs;
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = a; b < n; ++b) {
        Coef c;
        // p~' W p~ -> coefficient of p~_a p~_b: W_ab + W_ba, or W_aa.
        auto w = [&](const GiNaC::matrix& W) { return a == b ? W(a, a) : W(a, b) + W(b, a); };
        ex rest = 0;
        for (unsigned i = 0; i < n; ++i) {
          if (gp(r, i).is_zero()) continue;
          ex t = -w(BdMB[i]);
          for (unsigned j = 0; j < n; ++j)
            if (!m.Md_Minv(i, j).is_zero()) t += m.Md_Minv(i, j) * w(dMd[j]);
          rest += gp(r, i) * t;
        }
        c.rest = GiNaC::normal(rest);
        // 2 J2(M_d p~) p~: alpha (i, j, l) puts alpha (M_d p~)_l p~_j in row i and
        // -alpha (M_d p~)_l p~_i in row j; (M_d p~)_l p~_x has the coefficient
        // [x = b] M_d(l, a) + [a != b][x = a] M_d(l, b) at p~_a p~_b.
        auto pm = [&](unsigned x, unsigned l) {
          ex v = 0;
          if (x == b) v += m.M_d(l, a);
          if (a != b && x == a) v += m.M_d(l, b);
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
  GiNaC::matrix w = na > 0 ? left_annihilator_by_minors(k.A)
                           : GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(static_cast<unsigned>(eqb.size())));
  for (unsigned r = 0; r < w.rows(); ++r) {
    ex c = 0;
    for (unsigned i = 0; i < w.cols(); ++i) c += w(r, i) * k.b(i, 0);
    c = GiNaC::normal(c);
    if (!expr::vanishes(c)) k.conditions.push_back(c.numer());
  }
  return k;
}

namespace {

// The solution of [A | b]: the pivot columns in order and the values of their alphas when the
// free alphas are 0.
struct Echelon {
  std::vector<unsigned> pivots;
  std::vector<ex> values;
};

// Gauss-Jordan elimination with a normal form at each step. Pivots are tested with
// zero_evidence (a nonzero is rejected numerically first) and the smallest nonzero entry of the
// column is taken. nullopt: no solution.
std::optional<Echelon> rational_echelon(std::vector<std::vector<ex>> rows, unsigned na) {
  Echelon out;
  std::size_t rank = 0;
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
    out.pivots.push_back(c);
    ++rank;
  }
  // Rows without a pivot must read 0 = 0.
  for (std::size_t r = rank; r < rows.size(); ++r)
    for (unsigned j = 0; j <= na; ++j)
      if (!rows[r][j].is_zero() && !expr::vanishes(rows[r][j])) return std::nullopt;
  // Pivot rows: alpha_c + sum_free (...) alpha_free = b, with the free alphas 0.
  for (std::size_t r = 0; r < rank; ++r) out.values.push_back(rows[r][na]);
  return out;
}

using Dense = std::vector<std::vector<double>>;

// The rows' values at a point (every symbol a fixed pseudo-random number in [0.3, 2.3]); nullopt
// when an entry has no finite real value there (an unknown function left, a pole).
std::optional<Dense> values_at_a_point(const std::vector<std::vector<ex>>& rows, unsigned seed) {
  GiNaC::exset symbols;
  for (const auto& row : rows)
    for (const auto& e : row)
      for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) symbols.insert(*it);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(300, 2300);
  // The coordinates as floating numbers of evaluate's 30 digits: exact rationals raised to the
  // high powers of a controller's entries make numbers of many digits before evalf.
  GiNaC::exmap point;
  const long digits = GiNaC::Digits;
  GiNaC::Digits = 30;
  for (const auto& x : symbols) point[x] = GiNaC::numeric(pick(rng), 1000).evalf();
  GiNaC::Digits = digits;
  Dense out;
  for (const auto& row : rows) {
    out.emplace_back();
    for (const auto& e : row) {
      const auto v = e.is_zero() ? std::optional<double>(0) : expr::evaluate(e, point);
      if (!v || !std::isfinite(*v)) return std::nullopt;
      out.back().push_back(*v);
    }
  }
  return out;
}

// The pivot structure of [A | b] from its values at a point: forward elimination in the order
// of the columns (the largest entry of a column as its pivot), so the pivot columns are the
// first independent ones, as in the symbolic elimination. `rows[k]` is the row that gave the
// pivot of `cols[k]`. nullopt when the values say the system has no solution (the symbolic
// elimination then decides).
struct PivotStructure {
  std::vector<unsigned> cols;
  std::vector<std::size_t> rows;
};
std::optional<PivotStructure> pivot_structure(Dense a, unsigned na) {
  double scale = 0;
  for (const auto& r : a)
    for (double v : r) scale = std::max(scale, std::abs(v));
  const double tol = 1e-9 * std::max(scale, 1.0);
  std::vector<std::size_t> order(a.size());
  for (std::size_t r = 0; r < a.size(); ++r) order[r] = r;
  PivotStructure out;
  std::size_t rank = 0;
  for (unsigned c = 0; c < na && rank < a.size(); ++c) {
    std::size_t best = rank;
    for (std::size_t r = rank; r < a.size(); ++r)
      if (std::abs(a[order[r]][c]) > std::abs(a[order[best]][c])) best = r;
    if (std::abs(a[order[best]][c]) <= tol) continue;
    std::swap(order[rank], order[best]);
    const auto& p = a[order[rank]];
    for (std::size_t r = rank + 1; r < a.size(); ++r) {
      auto& row = a[order[r]];
      const double f = row[c] / p[c];
      for (unsigned j = c; j <= na; ++j) row[j] -= f * p[j];
    }
    out.cols.push_back(c);
    out.rows.push_back(order[rank]);
    ++rank;
  }
  for (std::size_t r = rank; r < a.size(); ++r)
    if (std::abs(a[order[r]][na]) > tol) return std::nullopt;
  return out;
}

// The alphas of the pivot columns from the square system of the pivot rows (the free alphas 0),
// by Gaussian elimination and back substitution in the order the values gave, whose pivots are
// nonzero at that point and so nonzero. Checked on every row at a second point; nullopt when
// that fails (the full elimination then decides).
std::optional<Echelon> square_echelon(const std::vector<std::vector<ex>>& rows, unsigned na) {
  const auto values = values_at_a_point(rows, 12345);
  if (!values) return std::nullopt;
  const auto st = pivot_structure(*values, na);
  if (!st) return std::nullopt;
  const std::size_t r = st->cols.size();
  std::vector<std::vector<ex>> S(r);
  for (std::size_t i = 0; i < r; ++i) {
    for (unsigned c : st->cols) S[i].push_back(rows[st->rows[i]][c]);
    S[i].push_back(rows[st->rows[i]][na]);
  }
  for (std::size_t k = 0; k < r; ++k) {
    if (S[k][k].is_zero()) return std::nullopt;  // not expected: it is nonzero at the point
    for (std::size_t i = k + 1; i < r; ++i) {
      if (S[i][k].is_zero()) continue;
      const ex f = expr::reduced_fraction(S[i][k] / S[k][k]);
      S[i][k] = 0;
      for (std::size_t j = k + 1; j <= r; ++j)
        if (!S[k][j].is_zero()) S[i][j] = expr::reduced_fraction(S[i][j] - f * S[k][j]);
    }
  }
  std::vector<ex> x(r);
  for (std::size_t k = r; k-- > 0;) {
    ex v = S[k][r];
    for (std::size_t j = k + 1; j < r; ++j)
      if (!S[k][j].is_zero()) v -= S[k][j] * x[j];
    x[k] = expr::reduced_fraction(v / S[k][k]);
  }
  // Every row (the ones left out too) at another point.
  std::vector<std::vector<ex>> residual;
  for (const auto& row : rows) {
    ex e = -row[na];
    for (std::size_t k = 0; k < r; ++k) e += row[st->cols[k]] * x[k];
    residual.push_back({e});
  }
  const auto check = values_at_a_point(residual, 54321);
  if (!check) return std::nullopt;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    double size = std::abs((*values)[i][na]);
    for (double v : (*values)[i]) size = std::max(size, std::abs(v));
    if (std::abs((*check)[i][0]) > 1e-8 * std::max(size, 1.0)) return std::nullopt;
  }
  return Echelon{st->cols, x};
}

}  // namespace

GiNaC::matrix left_annihilator_by_minors(const GiNaC::matrix& A) {
  const unsigned n = A.rows(), m = A.cols();
  // A small system is eliminated at once (the values and minors would cost more).
  if (n * m < 24) return left_annihilator(A);
  // Rows of A^T (as in left_annihilator), and the same with the unknowns' calls as symbols.
  std::vector<std::vector<ex>> a(m, std::vector<ex>(n)), named(m, std::vector<ex>(n + 1, 0));
  GiNaC::exmap calls;
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < n; ++j) {
      a[i][j] = GiNaC::normal(A(j, i));
      for (const ex& c : expr::unknown_function_calls(a[i][j]))
        if (!calls.count(c)) calls.emplace(c, GiNaC::symbol());
    }
  for (unsigned i = 0; i < m; ++i)
    for (unsigned j = 0; j < n; ++j) named[i][j] = a[i][j].subs(calls, GiNaC::subs_options::no_pattern);
  const auto values = values_at_a_point(named, 24680);
  const auto st = values ? pivot_structure(*values, n) : std::nullopt;
  if (!st) return left_annihilator(A);
  const unsigned r = static_cast<unsigned>(st->cols.size());
  std::vector<std::vector<ex>> rows;
  for (unsigned f = 0; f < n; ++f) {
    if (std::find(st->cols.begin(), st->cols.end(), f) != st->cols.end()) continue;
    // [S | A_f] without its column j, for each j (the last column is f's).
    std::vector<ex> v(n, 0);
    for (unsigned j = 0; j <= r; ++j) {
      GiNaC::matrix M(r, r);
      for (unsigned i = 0; i < r; ++i)
        for (unsigned c = 0, col = 0; c <= r; ++c) {
          if (c == j) continue;
          M(i, col++) = c < r ? a[st->rows[i]][st->cols[c]] : a[st->rows[i]][f];
        }
      const ex minor = r == 0 ? ex(1) : expr::determinant(M);
      v[j < r ? st->cols[j] : f] = (j % 2 == 0 ? minor : -minor);
    }
    if (expr::vanishes(v[f])) return left_annihilator(A);  // not expected: S is nonsingular at the point
    // The minors share factors of det S = v[f]: each irreducible one divided out where it
    // divides them all (exact divisions of polynomials, the calls standing as symbols), before
    // clean_row's gcd.
    {
      GiNaC::exmap repl;
      std::vector<ex> poly(n);
      for (unsigned j = 0; j < n; ++j) poly[j] = v[j].to_polynomial(repl).expand();
      const ex fs = expr::factor(poly[f]);
      for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(fs) ? fs.nops() : 1); ++i) {
        const ex g = GiNaC::is_a<GiNaC::mul>(fs) ? fs.op(i) : fs;
        const ex base = GiNaC::is_a<GiNaC::power>(g) ? g.op(0) : g;
        int times = GiNaC::is_a<GiNaC::power>(g) ? GiNaC::ex_to<GiNaC::numeric>(g.op(1)).to_int() : 1;
        if (GiNaC::is_a<GiNaC::numeric>(base)) continue;
        for (; times > 0; --times) {
          std::vector<ex> q(n);
          bool all = true;
          for (unsigned j = 0; j < n && all; ++j) all = poly[j].is_zero() || GiNaC::divide(poly[j], base, q[j]);
          if (!all) break;
          for (unsigned j = 0; j < n; ++j)
            if (!poly[j].is_zero()) poly[j] = q[j];
        }
      }
      for (unsigned j = 0; j < n; ++j) v[j] = poly[j].subs(repl, GiNaC::subs_options::no_pattern);
    }
    // A formal zero (sines and cosines as independent symbols, as in the elimination): a row
    // that vanishes only by sin^2 + cos^2 = 1 means the values chose other pivot rows than the
    // elimination would, whose null vector can differ from its by a factor such as cos q.
    for (unsigned i = 0; i < m; ++i) {
      ex e = 0;
      for (unsigned j = 0; j < n; ++j) e += a[i][j] * v[j];
      if (!e.expand().is_zero() && !GiNaC::normal(e).is_zero()) return left_annihilator(A);
    }
    expr::clean_row(v);
    for (auto& e : v) e = expr::pythagorean_reduced(e);
    rows.push_back(std::move(v));
  }
  GiNaC::matrix out(static_cast<unsigned>(rows.size()), n);
  for (unsigned i = 0; i < rows.size(); ++i)
    for (unsigned j = 0; j < n; ++j) out(i, j) = rows[i][j];
  return out;
}

std::optional<GiNaC::matrix> solve_J2(const Kinetic& k, const GiNaC::exmap& substitution,
                                      std::vector<GiNaC::symbol>* free) {
  // [A | b] with the substitution, in the order of the alphas: the pivot columns are the first
  // independent ones and the free alphas are 0 (the particular solution lsolve gives).
  const unsigned na = static_cast<unsigned>(k.alpha.size());
  std::vector<std::vector<ex>> rows;
  for (unsigned r = 0; r < k.A.rows(); ++r) {
    std::vector<ex> row;
    bool zero = true;
    for (unsigned l = 0; l < na; ++l) {
      row.push_back(expr::reduced_fraction(k.A(r, l).subs(substitution, GiNaC::subs_options::no_pattern)));
      zero = zero && row.back().is_zero();
    }
    row.push_back(expr::reduced_fraction(k.b(r, 0).subs(substitution, GiNaC::subs_options::no_pattern)));
    zero = zero && row.back().is_zero();
    if (!zero) rows.push_back(std::move(row));
  }
  // The square system the values at a point single out, else the whole elimination.
  std::optional<Echelon> ech = square_echelon(rows, na);
  if (!ech) ech = rational_echelon(rows, na);
  if (!ech) return std::nullopt;
  GiNaC::exmap sol;
  for (const auto& a : k.alpha) sol[a] = 0;
  for (std::size_t r = 0; r < ech->pivots.size(); ++r) sol[k.alpha[ech->pivots[r]]] = ech->values[r];
  if (free)
    for (unsigned c = 0; c < na; ++c)
      if (std::find(ech->pivots.begin(), ech->pivots.end(), c) == ech->pivots.end()) free->push_back(k.alpha[c]);
  GiNaC::matrix J = GiNaC::ex_to<GiNaC::matrix>(GiNaC::ex(k.J2).subs(sol, GiNaC::subs_options::no_pattern));
  // J2 is skew (J2(j, i) = -J2(i, j) in the alphas): each pair normalized once.
  for (unsigned i = 0; i < J.rows(); ++i)
    for (unsigned j = 0; j < J.cols(); ++j) {
      if (j < i && (k.J2(i, j) + k.J2(j, i)).is_zero()) J(i, j) = -J(j, i);
      else J(i, j) = expr::reduced_fraction(J(i, j));
    }
  return J;
}

bool kinetic_holds(const Kinetic& k, const GiNaC::exmap& substitution, const GiNaC::matrix& J) {
  // E~ = E0 + 2 G_perp J(M_d p~) p~ (see kinetic_matching) with the substitution.
  const auto& p = k.p;
  const unsigned n = static_cast<unsigned>(p.size());
  GiNaC::exmap to_tilde;  // p_l -> (M_d p~)_l
  for (unsigned l = 0; l < n; ++l) {
    ex v = 0;
    for (unsigned c = 0; c < n; ++c) v += k.M_d(l, c).subs(substitution, GiNaC::subs_options::no_pattern) * p[c];
    to_tilde[p[l]] = v;
  }
  GiNaC::matrix Jp(n, n), pv(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    pv(i, 0) = p[i];
    for (unsigned j = 0; j < n; ++j) Jp(i, j) = J(i, j).subs(to_tilde, GiNaC::subs_options::no_pattern);
  }
  const GiNaC::matrix E2 = k.G_perp.mul(Jp).mul(pv).mul_scalar(2);
  // E~ (a quadratic form in p~) vanishes for all p~ iff its Taylor coefficients at p~ = 0 do;
  // they are free of p~ and much cheaper to normalize.
  std::vector<ex> pieces;
  for (unsigned r = 0; r < k.E.rows(); ++r) {
    const ex e = k.E(r, 0).subs(substitution, GiNaC::subs_options::no_pattern) + E2(r, 0);
    if (auto t = expr::taylor_pieces(e, p, 2)) pieces.insert(pieces.end(), t->begin(), t->end());
    else pieces.push_back(e);
  }
  // All at once, with zero_evidence's strength for the small pieces and the numeric test for
  // large ones (whose normal form with trigonometric terms can take seconds).
  for (const auto& ev : expr::rows_zero_evidence(pieces, 2000, true))
    if (!ev) return false;
  return true;
}

}  // namespace idapbc::matching
