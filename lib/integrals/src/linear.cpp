// Invariants of linear fields from the structure of A (see linear.hpp).
#include "idapbc/integrals/linear.hpp"

#include <algorithm>
#include <tuple>

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;
using Mat = std::vector<std::vector<ex>>;

// A decision (is this entry zero?) that depends on a parameter's value.
struct Undecided {};

constexpr std::size_t kMaxDimension = 40;        // numbers only
constexpr std::size_t kMaxParametricDimension = 8;  // entries with parameters

ex simp(const ex& e) { return GiNaC::is_a<numeric>(e) ? e : GiNaC::normal(e); }

// Reduced row echelon form in place (row r has 1 in column pivots[r], the other pivot columns
// 0); the pivot columns. A pivot is a nonzero number, taken in any column still open (an entry
// in the parameters is eliminated by one, never divided by); when only entries in the
// parameters remain, whether they vanish decides the rank: Undecided.
std::vector<std::size_t> rref(Mat& m, std::size_t cols) {
  std::vector<std::size_t> pivots;
  std::vector<bool> used(cols, false);
  for (std::size_t r = 0; r < m.size(); ++r) {
    std::size_t pr = m.size(), pc = cols;
    for (std::size_t c = 0; c < cols && pr == m.size(); ++c) {
      if (used[c]) continue;
      for (std::size_t i = r; i < m.size(); ++i)
        if (GiNaC::is_a<numeric>(m[i][c]) && !m[i][c].is_zero()) {
          pr = i;
          pc = c;
          break;
        }
    }
    if (pr == m.size()) {
      for (std::size_t i = r; i < m.size(); ++i)
        for (std::size_t c = 0; c < cols; ++c)
          if (!m[i][c].is_zero()) throw Undecided();
      break;
    }
    std::swap(m[pr], m[r]);
    const ex inv = 1 / m[r][pc];
    for (std::size_t j = 0; j < cols; ++j)
      if (!m[r][j].is_zero()) m[r][j] = simp(m[r][j] * inv);
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (i == r || m[i][pc].is_zero()) continue;
      const ex f = m[i][pc];
      for (std::size_t j = 0; j < cols; ++j)
        if (!m[r][j].is_zero()) m[i][j] = simp(m[i][j] - f * m[r][j]);
    }
    pivots.push_back(pc);
    used[pc] = true;
  }
  return pivots;
}

std::size_t rank_of(const std::vector<std::vector<ex>>& vectors, std::size_t dim) {
  Mat m = vectors;
  return rref(m, dim).size();
}

// A basis of {v : m v = 0}.
std::vector<std::vector<ex>> kernel(Mat m, std::size_t cols) {
  const auto pivots = rref(m, cols);
  std::vector<std::vector<ex>> out;
  for (std::size_t f = 0; f < cols; ++f) {
    if (std::find(pivots.begin(), pivots.end(), f) != pivots.end()) continue;
    std::vector<ex> v(cols, 0);
    v[f] = 1;
    for (std::size_t r = 0; r < pivots.size(); ++r) v[pivots[r]] = simp(-m[r][f]);
    out.push_back(v);
  }
  return out;
}

Mat multiply(const Mat& a, const Mat& b) {
  const std::size_t n = a.size(), k = b.size(), m = b.empty() ? 0 : b[0].size();
  Mat c(n, std::vector<ex>(m, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t l = 0; l < k; ++l) {
      if (a[i][l].is_zero()) continue;
      for (std::size_t j = 0; j < m; ++j)
        if (!b[l][j].is_zero()) c[i][j] += a[i][l] * b[l][j];
    }
  for (auto& row : c)
    for (auto& e : row) e = simp(e);
  return c;
}

std::vector<ex> apply_to(const Mat& a, const std::vector<ex>& v) {
  std::vector<ex> out(a.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < v.size(); ++j)
      if (!a[i][j].is_zero() && !v[j].is_zero()) out[i] += a[i][j] * v[j];
    out[i] = simp(out[i]);
  }
  return out;
}

// The coefficients of the characteristic polynomial det(t I - M), c[0] + ... + c[N] t^N, by
// Faddeev-LeVerrier; nullopt unless every one is a number.
std::optional<std::vector<numeric>> characteristic(const Mat& M) {
  const std::size_t N = M.size();
  std::vector<numeric> c(N + 1, 0);
  c[N] = 1;
  Mat Mk(N, std::vector<ex>(N, 0));  // M_0 = 0
  for (std::size_t k = 1; k <= N; ++k) {
    Mat next = multiply(M, Mk);
    for (std::size_t i = 0; i < N; ++i) next[i][i] = simp(next[i][i] + c[N - k + 1]);
    Mk = std::move(next);
    const Mat MMk = multiply(M, Mk);
    ex tr = 0;
    for (std::size_t i = 0; i < N; ++i) tr += MMk[i][i];
    tr = simp(tr);
    if (!GiNaC::is_a<numeric>(tr)) return std::nullopt;  // an eigenvalue depends on a parameter
    c[N - k] = -GiNaC::ex_to<numeric>(tr) / numeric(static_cast<long>(k));
  }
  return c;
}

struct Chain {  // linear forms l_1..l_k: X l_1 = lambda l_1, X l_i = lambda l_i + l_{i-1}
  numeric lambda;
  std::vector<ex> forms;
};
struct Pair {  // X u = v, X v = -p v - q u (t^2 + p t + q irreducible over the reals)
  numeric p, q;
  ex u, v;
};

ex form(const std::vector<ex>& w, const std::vector<ex>& vars) {
  ex s = 0;
  for (std::size_t i = 0; i < w.size(); ++i) s += w[i] * vars[i];
  return s;
}

// The left Jordan chains of M for the rational eigenvalue lambda of multiplicity m.
std::vector<Chain> chains(const Mat& Mt, const numeric& lambda, std::size_t m, const std::vector<ex>& vars,
                          const Deadline& deadline) {
  const std::size_t N = Mt.size();
  Mat B = Mt;
  for (std::size_t i = 0; i < N; ++i) B[i][i] = simp(B[i][i] - lambda);
  std::vector<std::vector<std::vector<ex>>> K = {{}};  // K[j] a basis of ker B^j
  Mat P = B;
  while (K.back().size() < m) {
    deadline.check();
    if (K.size() > m) throw Undecided();  // cannot happen for exact arithmetic
    K.push_back(kernel(P, N));
    if (K.back().size() < m) P = multiply(P, B);
  }
  std::vector<std::pair<std::vector<ex>, std::size_t>> heads;  // head, chain length
  auto power = [&](std::vector<ex> v, std::size_t times) {
    for (std::size_t t = 0; t < times; ++t) v = apply_to(B, v);
    return v;
  };
  for (std::size_t j = K.size() - 1; j >= 1; --j) {
    deadline.check();
    std::vector<std::vector<ex>> S = K[j - 1];
    for (const auto& [h, len] : heads) S.push_back(power(h, len - j));
    std::size_t r = rank_of(S, N);
    for (const auto& v : K[j]) {
      S.push_back(v);
      const std::size_t r2 = rank_of(S, N);
      if (r2 > r) {
        heads.push_back({v, j});
        r = r2;
      } else {
        S.pop_back();
      }
    }
  }
  std::vector<Chain> out;
  for (const auto& [h, len] : heads) {
    Chain c{lambda, {}};
    for (std::size_t k = 1; k <= len; ++k) c.forms.push_back(form(power(h, len - k), vars));
    out.push_back(std::move(c));
  }
  return out;
}

// The real invariant planes of M for t^2 + p t + q (semisimple only).
std::vector<Pair> pairs(const Mat& Mt, const numeric& p, const numeric& q, std::size_t m,
                        const std::vector<ex>& vars) {
  const std::size_t N = Mt.size();
  Mat C = multiply(Mt, Mt);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) C[i][j] = simp(C[i][j] + p * Mt[i][j] + (i == j ? ex(q) : ex(0)));
  const auto K = kernel(C, N);
  if (K.size() != 2 * m) throw Undecided();  // a defective complex eigenvalue: not handled
  std::vector<std::vector<ex>> S;
  std::vector<Pair> out;
  for (const auto& v : K) {
    S.push_back(v);
    if (rank_of(S, N) < S.size()) {
      S.pop_back();
      continue;
    }
    const auto w = apply_to(Mt, v);
    S.push_back(w);
    out.push_back({p, q, form(v, vars), form(w, vars)});
  }
  return out;
}

// sum_{i<k} (-s)^i / i! l_{k-i}: X of it is lambda times it when X s = 1 (the chain's flow
// run back to s = 0).
ex pulled_back(const std::vector<ex>& l, std::size_t k, const ex& s) {
  ex out = 0, power = 1;
  numeric fact = 1;
  for (std::size_t i = 0; i < k; ++i) {
    if (i > 0) {
      power *= -s;
      fact *= numeric(static_cast<long>(i));
    }
    out += power / fact * l[k - 1 - i];
  }
  return out;
}

}  // namespace

std::optional<std::vector<LinearInvariant>> linear_invariants(const Operator& op, const std::vector<symbol>& x,
                                                              const Deadline& deadline) {
  const std::size_t n = x.size();
  if (n < 2 || op.coefficients.size() != n || n + 1 > kMaxDimension) return std::nullopt;
  // X = A x + b with A, b free of x.
  Mat A(n, std::vector<ex>(n, 0));
  std::vector<ex> b(n, 0);
  bool parametric = false, affine = false;
  for (std::size_t i = 0; i < n; ++i) {
    const ex P = op.coefficients[i].expand();
    for (const auto& v : x)
      if (!P.is_polynomial(v) || P.degree(v) > 1) return std::nullopt;
    ex rest = P;
    for (std::size_t j = 0; j < n; ++j) {
      A[i][j] = P.coeff(x[j], 1);
      rest -= A[i][j] * x[j];
    }
    b[i] = rest.expand();
    auto free_of_x = [&](const ex& e) {
      for (const auto& v : x)
        if (e.has(v)) return false;
      return true;
    };
    if (!free_of_x(b[i])) return std::nullopt;
    for (const auto& a : A[i]) {
      if (!free_of_x(a)) return std::nullopt;
      if (!GiNaC::is_a<numeric>(a)) parametric = true;
    }
    if (!GiNaC::is_a<numeric>(b[i])) parametric = true;
    if (!b[i].is_zero()) affine = true;
  }
  // The augmented field [A b; 0 0] in (x, one) when b != 0; one = 1 at the end.
  const symbol one("linear_one");
  std::vector<ex> vars(x.begin(), x.end());
  const std::size_t N = affine ? n + 1 : n;
  if (parametric && N > kMaxParametricDimension) return std::nullopt;
  Mat M(N, std::vector<ex>(N, 0));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) M[i][j] = A[i][j];
    if (affine) M[i][n] = b[i];
  }
  if (affine) vars.push_back(one);
  Mat Mt(N, std::vector<ex>(N, 0));
  bool zero = true;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      Mt[i][j] = M[j][i];
      zero = zero && M[i][j].is_zero();
    }
  if (zero) return std::nullopt;

  std::vector<Chain> real;
  std::vector<Pair> complex;
  try {
    const auto c = characteristic(M);
    if (!c) return std::nullopt;
    deadline.check();
    const symbol t("linear_t");
    ex poly = 0;
    for (std::size_t k = 0; k <= N; ++k) poly += (*c)[k] * GiNaC::pow(t, static_cast<int>(k));
    const ex f = GiNaC::factor(poly);
    // Eigenvalues in a fixed order (GiNaC's factor order follows its memory-dependent hashes).
    std::vector<std::pair<numeric, std::size_t>> roots;                      // lambda, multiplicity
    std::vector<std::tuple<numeric, numeric, std::size_t>> quadratics;  // p, q, multiplicity
    const ex factors = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
    for (std::size_t i = 0; i < factors.nops(); ++i) {
      ex g = factors.op(i);
      std::size_t mult = 1;
      if (GiNaC::is_a<GiNaC::power>(g)) {
        mult = static_cast<std::size_t>(GiNaC::ex_to<numeric>(g.op(1)).to_int());
        g = g.op(0);
      }
      if (!g.has(t)) continue;
      const int d = g.degree(t);
      if (d == 1) {
        roots.push_back({GiNaC::ex_to<numeric>(-g.coeff(t, 0) / g.coeff(t, 1)), mult});
      } else if (d == 2) {
        const numeric lead = GiNaC::ex_to<numeric>(g.coeff(t, 2));
        const numeric p = GiNaC::ex_to<numeric>(g.coeff(t, 1)) / lead, q = GiNaC::ex_to<numeric>(g.coeff(t, 0)) / lead;
        if (!(p * p - 4 * q).is_negative()) return std::nullopt;  // irrational real eigenvalues
        quadratics.push_back({p, q, mult});
      } else {
        return std::nullopt;
      }
    }
    std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::sort(quadratics.begin(), quadratics.end(), [](const auto& a, const auto& b) {
      return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) < std::get<0>(b) : std::get<1>(a) < std::get<1>(b);
    });
    // Zero first (its chains give the rational time function), then by value.
    std::stable_partition(roots.begin(), roots.end(), [](const auto& r) { return r.first.is_zero(); });
    for (const auto& [lambda, mult] : roots)
      for (auto& ch : chains(Mt, lambda, mult, vars, deadline)) real.push_back(std::move(ch));
    for (const auto& [p, q, mult] : quadratics)
      for (auto& pr : pairs(Mt, p, q, mult, vars)) complex.push_back(std::move(pr));
  } catch (const Undecided&) {
    return std::nullopt;
  }

  // One time function tau (X tau = 1): a nilpotent chain of length >= 2 (rational), else a
  // real eigenvalue (a logarithm), else a complex pair (an angle).
  enum class Tau { rational, log, angle } kind;
  std::size_t which = 0;
  auto find = [&](auto pred) {
    for (std::size_t i = 0; i < real.size(); ++i)
      if (pred(real[i])) return i;
    return real.size();
  };
  if ((which = find([](const Chain& c) { return c.lambda.is_zero() && c.forms.size() >= 2; })) < real.size()) {
    kind = Tau::rational;
  } else if ((which = find([](const Chain& c) { return !c.lambda.is_zero(); })) < real.size()) {
    kind = Tau::log;
  } else if (!complex.empty()) {
    kind = Tau::angle;
    which = 0;
  } else {
    return std::nullopt;  // only invariant forms: the field is zero
  }
  auto angle = [](const Pair& pr) {  // X theta = -beta
    const ex beta = GiNaC::sqrt(pr.q - pr.p * pr.p / 4);
    return std::make_pair(GiNaC::atan((pr.v + pr.p * pr.u / 2) / (beta * pr.u)), beta);
  };
  ex tau;
  if (kind == Tau::rational) {
    tau = real[which].forms[1] / real[which].forms[0];
  } else if (kind == Tau::log) {
    tau = GiNaC::log(real[which].forms[0]) / real[which].lambda;
  } else {
    auto [theta, beta] = angle(complex[0]);
    tau = -theta / beta;
  }
  // F with X F = kappa F, made invariant: F exp(-kappa tau), with integer powers when tau is a
  // logarithm (F^Q l^P for -kappa/mu = P/Q).
  auto darboux = [&](const ex& F, const numeric& kappa) -> ex {
    if (kappa.is_zero()) return F;
    if (kind == Tau::log) {
      const numeric r = -kappa / real[which].lambda;
      return GiNaC::pow(F, r.denom()) * GiNaC::pow(real[which].forms[0], r.numer());
    }
    return F * GiNaC::exp(-kappa * tau);
  };

  std::vector<LinearInvariant> out;
  auto emit = [&](const ex& e, const std::string& method) {
    ex v = GiNaC::normal(affine ? e.subs(one == 1) : e);
    out.push_back({v, "linear field: " + method});
  };
  for (std::size_t i = 0; i < real.size(); ++i) {
    deadline.check();
    const Chain& c = real[i];
    const auto& l = c.forms;
    const bool is_tau = (kind == Tau::rational || kind == Tau::log) && i == which;
    if (c.lambda.is_zero()) {
      emit(l[0], "an invariant linear form");
      for (std::size_t k = (is_tau ? 3 : 2); k <= l.size(); ++k) {
        // Multiplied by a power of the time function's denominator (an invariant): a polynomial.
        const ex scale = GiNaC::pow(real[which].forms[0], static_cast<int>(is_tau ? k - 2 : k - 1));
        emit((scale * pulled_back(l, k, tau)).expand(), "a nilpotent Jordan chain");
      }
      continue;
    }
    // lambda != 0: sigma = l_2/l_1 has X sigma = 1; psi_k = l_1^(k-2) pulled_back has cofactor
    // (k-1) lambda.
    if (!is_tau) emit(darboux(l[0], c.lambda), "a ratio of powers (real eigenvalues)");
    if (l.size() >= 2) emit(l[1] / l[0] - tau, "a difference of time functions");
    for (std::size_t k = 3; k <= l.size(); ++k) {
      const ex sigma = l[1] / l[0];
      emit((GiNaC::pow(l[0], static_cast<int>(k) - 2) * pulled_back(l, k, sigma)).expand() /
               GiNaC::pow(l[0], static_cast<int>(k) - 1),
           "a Jordan chain of a real eigenvalue");
    }
  }
  for (std::size_t i = 0; i < complex.size(); ++i) {
    deadline.check();
    const Pair& pr = complex[i];
    const ex R = pr.q * pr.u * pr.u + pr.p * pr.u * pr.v + pr.v * pr.v;  // X R = -p R
    emit(darboux(R, -pr.p), "a radius (complex eigenvalues)");
    if (kind == Tau::angle && i == 0) continue;
    auto [theta, beta] = angle(pr);
    emit(-theta / beta - tau, "an angle (complex eigenvalues)");
  }
  return out;
}

}  // namespace idapbc::integrals
