// Common invariants of vector fields (see first_integrals.hpp).
#include "idapbc/integrals/first_integrals.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <random>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/gave_up.hpp"
#include "idapbc/integrals/darboux.hpp"
#include "idapbc/integrals/linear.hpp"
#include "idapbc/integrals/multipliers.hpp"
#include "idapbc/integrals/ode.hpp"
#include "idapbc/integrals/time_functions.hpp"

namespace idapbc::integrals {

namespace {

using GiNaC::ex;
using GiNaC::symbol;

// Numeric rank of rows of expressions evaluated at a few random points (three where all
// of them are real and finite: (x3 - 2*x1)^b is not at most points, and a rank of 0 from
// no point at all is wrong).
std::size_t numeric_rank(const std::vector<std::vector<ex>>& rows, const std::vector<symbol>& x,
                         const Deadline* deadline = nullptr) {
  if (rows.empty()) return 0;
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> pick(0.3, 1.7);
  std::size_t best = 0;
  GiNaC::exset syms;
  for (const auto& r : rows)
    for (const auto& e : r) {
      for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) syms.insert(*it);
    }
  int good = 0;
  for (int attempt = 0; attempt < 40 && good < 3; ++attempt) {
    GiNaC::exmap point;
    for (const auto& s : syms) point[s] = GiNaC::numeric(std::round(pick(rng) * 1e6) / 1e6);
    std::vector<std::vector<double>> m;
    bool ok = true;
    for (const auto& r : rows) {
      std::vector<double> row;
      for (const auto& e : r) {
        if (deadline) deadline->check();
        auto v = expr::evaluate(e, point);
        if (!v || !std::isfinite(*v)) {
          ok = false;
          break;
        }
        row.push_back(*v);
      }
      if (!ok) break;
      m.push_back(row);
    }
    if (!ok) continue;
    ++good;
    // Gaussian elimination with partial pivoting.
    std::size_t rank = 0, cols = m[0].size();
    double scale = 0;
    for (const auto& r : m)
      for (double v : r) scale = std::max(scale, std::abs(v));
    double tol = 1e-9 * std::max(1.0, scale);
    for (std::size_t c = 0; c < cols && rank < m.size(); ++c) {
      std::size_t piv = rank;
      for (std::size_t i = rank; i < m.size(); ++i)
        if (std::abs(m[i][c]) > std::abs(m[piv][c])) piv = i;
      if (std::abs(m[piv][c]) < tol) continue;
      std::swap(m[piv], m[rank]);
      for (std::size_t i = rank + 1; i < m.size(); ++i) {
        double f = m[i][c] / m[rank][c];
        for (std::size_t j = c; j < cols; ++j) m[i][j] -= f * m[rank][j];
      }
      ++rank;
    }
    best = std::max(best, rank);
  }
  (void)x;
  return best;
}

bool is_common(const ex& phi, const std::vector<Operator>& ops, const std::vector<symbol>& x) {
  for (const auto& op : ops)
    if (!expr::vanishes(apply(op, phi, x))) return false;
  return true;
}

class Collector {
 public:
  Collector(const std::vector<Operator>& ops, const std::vector<symbol>& x, std::size_t wanted)
      : ops_(ops), x_(x), wanted_(wanted) {}

  bool done() const { return found_.size() >= wanted_; }
  const std::vector<Invariant>& found() const { return found_; }

  // Adds phi if it is a common invariant independent of those found.
  bool offer(const ex& phi, const std::string& method, std::vector<ex> multipliers = {}) {
    if (done()) return false;
    bool depends = false;
    for (const auto& v : x_)
      if (phi.has(v)) depends = true;
    if (!depends || !is_common(phi, ops_, x_)) return false;
    // The Jacobian rows of the invariants found are kept: one new row per candidate.
    std::vector<ex> row;
    for (const auto& v : x_) row.push_back(phi.diff(v));
    std::vector<std::vector<ex>> rows = rows_;
    rows.push_back(row);
    if (numeric_rank(rows, x_) < rows.size()) return false;
    rows_ = std::move(rows);
    if (multipliers.empty()) multipliers = std::move(row);
    found_.push_back({phi, method, std::move(multipliers)});
    return true;
  }

 private:
  const std::vector<Operator>& ops_;
  const std::vector<symbol>& x_;
  std::size_t wanted_;
  std::vector<Invariant> found_;
  std::vector<std::vector<ex>> rows_;  // d found_[k] / dx
};

// Invariants of a single field from closed pairs, then by reduction: an
// invariant psi linear in a variable x_k gives x_k = (c - B)/A on its level
// sets, which may close further pairs (Sneddon ch. 2, sec. 3).
// Past a time limit, only invariants of fewer nodes than this are still tested and kept.
constexpr std::size_t kSmallAfterLimit = 200;

// `out` receives each invariant as it is found, so that what was found before a time limit
// (Timeout, thrown by deadline.check()) is still there for the caller.
void pair_integrals(const Operator& op, const std::vector<symbol>& x, const Deadline& deadline,
                    std::vector<Invariant>& out) {
  const std::size_t n = x.size();
  std::vector<symbol> constants;
  for (std::size_t k = 0; k < n; ++k)
    if (op.coefficients[k].is_zero()) {
      constants.push_back(x[k]);
      std::vector<ex> lam(n, 0);
      lam[k] = 1;
      out.push_back({x[k], "zero coefficient", lam});
    }
  auto is_constant = [&](const symbol& v) {
    return std::find(constants.begin(), constants.end(), v) != constants.end();
  };
  std::vector<std::pair<std::size_t, std::size_t>> open;  // pairs not closed
  std::vector<ex> pair_found;
  for (std::size_t i = 0; i < n; ++i) {
    if (op.coefficients[i].is_zero()) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || op.coefficients[j].is_zero()) continue;
      deadline.check();
      ex F = GiNaC::normal(op.coefficients[j] / op.coefficients[i]);
      bool closed = true;
      for (std::size_t k = 0; k < n; ++k)
        if (k != i && k != j && F.has(x[k]) && !is_constant(x[k])) closed = false;
      if (!closed) {
        open.push_back({i, j});
        continue;
      }
      auto r = ode_first_integral(op.coefficients[i], op.coefficients[j], x[i], x[j]);
      if (!r) continue;
      std::vector<ex> lam(n, 0);  // the ratio dx_i/P_i = dx_j/P_j as P_j dx_i - P_i dx_j = 0
      lam[i] = op.coefficients[j];
      lam[j] = -op.coefficients[i];
      out.push_back({r->value, "closed pair (" + x[i].get_name() + ", " + x[j].get_name() +
                                   "): " + r->method, lam});
      pair_found.push_back(r->value);
    }
  }
  // Reduction: the other variables of an open pair eliminated one after another on the level
  // sets psi = c of invariants linear in them (x_k = (c - B)/A), until the pair closes.
  // A nonzero field has at most n - 1 independent invariants: stop once they are all found.
  // Decided again only when an invariant has arrived since the last test.
  std::size_t tested = 0;
  bool was_complete = false;
  auto complete = [&] {
    if (out.size() == tested) return was_complete;
    tested = out.size();
    std::vector<ex> vs;
    for (const auto& inv : out) vs.push_back(inv.value);
    was_complete = vs.size() + 1 >= n && jacobian_rank(vs, x, &deadline) + 1 >= n;
    return was_complete;
  };
  std::vector<symbol> levels;
  for (std::size_t k = 0; k < n; ++k) levels.emplace_back("c_level" + std::to_string(k));
  for (std::size_t round = 0; round < n && !open.empty() && !pair_found.empty(); ++round) {
    std::vector<std::pair<std::size_t, std::size_t>> still;
    bool progress = false;
    // Each invariant as found, and exponentiated (log z - log y is z/y, linear in z).
    std::vector<ex> forms;
    auto add_forms = [&](const ex& psi) {
      forms.push_back(psi);
      if (psi.has(GiNaC::log(GiNaC::wild())))
        forms.push_back(GiNaC::normal(expr::exp_to_power(expr::exp_of(psi))));
    };
    for (const ex& psi : pair_found) add_forms(psi);
    // The pairs with the fewest other variables first (each one found serves the next).
    auto others_of = [&](const std::pair<std::size_t, std::size_t>& p) {
      const ex F = op.coefficients[p.second] / op.coefficients[p.first];
      std::size_t m = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (k != p.first && k != p.second && F.has(x[k]) && !is_constant(x[k])) ++m;
      return m;
    };
    std::stable_sort(open.begin(), open.end(),
                     [&](const auto& a, const auto& b) { return others_of(a) < others_of(b); });
    for (const auto& [i, j] : open) {
      deadline.check();
      if (complete()) break;
      ex Fc = GiNaC::normal(op.coefficients[j] / op.coefficients[i]);
      GiNaC::exmap back, sol;  // level -> invariant; eliminated variable -> its value
      std::string names;
      bool closed = false;
      for (std::size_t step = 0; step < n; ++step) {
        std::vector<std::size_t> others;
        for (std::size_t k = 0; k < n; ++k)
          if (k != i && k != j && Fc.has(x[k]) && !is_constant(x[k])) others.push_back(k);
        if (others.empty()) {
          closed = true;
          break;
        }
        bool reduced = false;
        for (std::size_t k : others) {
          const symbol& xk = x[k];
          for (const ex& psi0 : forms) {
            // psi in the current coordinates (the variables eliminated so far replaced).
            const ex psi = sol.empty() ? psi0 : GiNaC::normal(psi0.subs(sol, GiNaC::subs_options::no_pattern));
            if (!psi.has(xk)) continue;
            const ex A = GiNaC::normal(psi.diff(xk));
            if (A.has(xk) || A.is_zero()) continue;
            const ex B = GiNaC::normal(psi - A * xk);
            if (B.has(xk)) continue;
            const symbol& c = levels[step];
            const ex value = (c - B) / A;
            Fc = GiNaC::normal(Fc.subs(xk == value));
            for (auto& [v, e] : sol) e = GiNaC::normal(e.subs(xk == value));
            sol[xk] = value;
            back[c] = psi0;
            names += (names.empty() ? "" : ", ") + xk.get_name();
            reduced = true;
            break;
          }
          if (reduced) break;
        }
        if (!reduced) break;
      }
      bool done = false;
      if (closed && !back.empty()) {
        if (auto r = ode_first_integral(1, Fc, x[i], x[j])) {
          // phi in the original variables can be large: each derivative after a deadline check.
          deadline.check();
          ex phi = r->value.subs(back, GiNaC::subs_options::no_pattern);
          std::vector<ex> lam;
          for (const auto& v : x) {
            deadline.check();
            lam.push_back(phi.diff(v));
          }
          out.push_back({phi, "reduction on " + names + " = (c - B)/A, then closed pair (" +
                                  x[i].get_name() + ", " + x[j].get_name() + "): " + r->method, lam});
          pair_found.push_back(phi);
          add_forms(phi);
          done = progress = true;
        }
      }
      if (!done) still.push_back({i, j});
    }
    open = still;
    if (!progress) break;
  }
}

}  // namespace

GiNaC::ex apply(const Operator& op, const GiNaC::ex& phi, const std::vector<GiNaC::symbol>& x) {
  ex r = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!op.coefficients[i].is_zero()) r += op.coefficients[i] * phi.diff(x[i]);
  return r;
}

std::size_t jacobian_rank(const std::vector<GiNaC::ex>& fs, const std::vector<GiNaC::symbol>& x,
                          const Deadline* deadline) {
  std::vector<std::vector<ex>> rows;
  for (const auto& f : fs) {
    std::vector<ex> r;
    for (const auto& v : x) r.push_back(f.diff(v));
    rows.push_back(r);
  }
  return numeric_rank(rows, x, deadline);
}

std::size_t field_rank(const std::vector<Operator>& ops, const std::vector<GiNaC::symbol>& x) {
  std::vector<std::vector<ex>> rows;
  for (const auto& op : ops) rows.push_back(op.coefficients);
  return numeric_rank(rows, x);
}

namespace {
std::vector<Invariant> collect_invariants(Collector& col, const std::vector<Operator>& ops,
                                          const std::vector<GiNaC::symbol>& x, std::size_t wanted,
                                          const Deadline& deadline, const GiNaC::exmap& values);
}  // namespace

std::vector<Invariant> first_integrals(const std::vector<Operator>& ops,
                                       const std::vector<GiNaC::symbol>& x, std::size_t wanted,
                                       const Deadline& deadline, const GiNaC::exmap& values) {
  Collector col(ops, x, wanted);
  try {
    return collect_invariants(col, ops, x, wanted, deadline, values);
  } catch (const InvariantsTimedOut&) {
    throw;
  } catch (const Timeout&) {  // what was found before the limit travels on
    InvariantsTimedOut t;
    t.found = col.found();
    throw t;
  }
}

namespace {
std::vector<Invariant> collect_invariants(Collector& col, const std::vector<Operator>& ops,
                                          const std::vector<GiNaC::symbol>& x, std::size_t wanted,
                                          const Deadline& deadline, const GiNaC::exmap& values) {
  if (wanted == 0) return {};
  // A stage that GiNaC gives up inside (it throws on some inputs, such as a heuristic gcd on
  // a term order that depends on the run) contributes nothing; the next one is tried
  // (expr::cas_attempt).
  // 0. A linear field X = A x + b: the invariants from A's structure (linear.hpp), before the
  // closed pairs and their reductions (which grow fast with n on a Jordan chain).
  if (ops.size() == 1) {
    expr::cas_attempt([&] {
      if (auto lin = linear_invariants(ops[0], x, deadline))
        for (const auto& r : *lin) {
          col.offer(r.value, r.method);
          if (col.done()) break;
        }
    });
    if (col.done()) return col.found();
  }
  // 1-2. Zero coefficients and closed pairs, field by field.
  std::vector<std::vector<Invariant>> per_op;
  for (const auto& op : ops) {
    per_op.emplace_back();
    auto offer_found = [&](std::size_t max_nodes) {
      for (const auto& inv : per_op.back())
        if (expr::tree_size(inv.value, max_nodes) < max_nodes)
          expr::cas_attempt([&] { col.offer(inv.value, inv.method, inv.multipliers); });
    };
    try {
      if (!expr::cas_attempt([&] { pair_integrals(op, x, deadline, per_op.back()); })) per_op.back().clear();
    } catch (const Timeout&) {
      // The invariants found before the limit are kept (and verified like any), the small ones
      // only: past the limit, testing a large one could take longer than the limit itself.
      offer_found(kSmallAfterLimit);
      throw;
    }
    offer_found(std::numeric_limits<std::size_t>::max());
    if (col.done()) return col.found();
  }
  // 3. Constant coefficients after a complete set of one field.
  for (std::size_t a = 0; a < ops.size() && ops.size() > 1 && !col.done(); ++a) expr::cas_attempt([&] {
    std::vector<ex> psi;
    for (const auto& inv : per_op[a]) {
      std::vector<ex> t = psi;
      t.push_back(inv.value);
      if (jacobian_rank(t, x) == t.size()) psi.push_back(inv.value);
    }
    if (psi.size() + 1 < x.size()) return;
    // C(b, k) = X_b psi_k, all constant?
    std::vector<std::vector<ex>> C;
    bool constant = true;
    for (std::size_t b = 0; b < ops.size() && constant; ++b) {
      if (b == a) continue;
      std::vector<ex> row;
      for (const auto& p : psi) {
        ex v = GiNaC::normal(apply(ops[b], p, x));
        for (const auto& s : x)
          if (v.has(s)) constant = false;
        row.push_back(v);
      }
      C.push_back(row);
    }
    if (!constant) return;
    GiNaC::matrix M(static_cast<unsigned>(C.size()), static_cast<unsigned>(psi.size()));
    for (unsigned r = 0; r < C.size(); ++r)
      for (unsigned k = 0; k < psi.size(); ++k) M(r, k) = C[r][k];
    // Null space of M by elimination on symbols.
    GiNaC::lst vars, eqs;
    std::vector<symbol> v;
    for (std::size_t k = 0; k < psi.size(); ++k) {
      v.emplace_back("v_" + std::to_string(k));
      vars.append(v.back());
    }
    for (unsigned r = 0; r < M.rows(); ++r) {
      ex e = 0;
      for (unsigned k = 0; k < M.cols(); ++k) e += M(r, k) * v[k];
      eqs.append(e == 0);
    }
    ex sol = GiNaC::lsolve(eqs, vars);
    if (sol.nops() == 0) return;
    ex combo = 0;
    for (std::size_t k = 0; k < psi.size(); ++k) combo += v[k] * psi[k];
    combo = combo.subs(sol);
    for (const auto& f : v) {
      if (!combo.has(f)) continue;
      GiNaC::exmap pick;
      for (const auto& g : v) pick[g] = g == f ? 1 : 0;
      col.offer(GiNaC::normal(combo.subs(pick)), "reduction to constant coefficients");
    }
  });
  if (col.done()) return col.found();
  // 4. Undetermined coefficients.
  for (int d = 1; d <= 4 && !col.done(); ++d) {
    deadline.check();
    expr::cas_attempt([&] {
      for (const auto& phi : ansatz_invariants(ops, x, d, deadline)) {
        col.offer(phi, "undetermined coefficients, degree " + std::to_string(d));
        if (col.done()) break;
      }
    });
  }
  // 4b. Time functions: tau_a - tau_b (helices, spirals: the angle of a rotation).
  for (const auto& op : ops) {
    if (col.done()) break;
    expr::cas_attempt([&] {
      for (const auto& r : time_invariants(time_functions(op, x, deadline, values))) {
        col.offer(r.value, "time functions: " + r.method);
        if (col.done()) break;
      }
    });
  }
  // 4c. Products of powers of Darboux polynomials (rational invariants such as a cross-ratio).
  if (!col.done()) expr::cas_attempt([&] {
    for (const auto& phi : darboux_invariants(darboux_polynomials(ops, x, deadline), x)) {
      col.offer(phi, "Darboux polynomials: a product of their powers");
      if (col.done()) break;
    }
  });
  // 5. Multiplier combinations (logarithmic, or integrable by the staged method).
  for (const auto& op : ops) {
    if (col.done()) break;
    expr::cas_attempt([&] {
      for (const auto& r : multiplier_invariants(op, x, deadline)) {
        col.offer(r.value, "multipliers (" + r.method + ")", r.multipliers);
        if (col.done()) break;
      }
    });
  }
  return col.found();
}
}  // namespace

}  // namespace idapbc::integrals
