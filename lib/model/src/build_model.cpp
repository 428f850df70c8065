// Spec -> checked model (see model.hpp).
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "idapbc/core/errors.hpp"
#include "idapbc/expr/algebra.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/model/model.hpp"

namespace idapbc::model {

namespace {

std::string str(const GiNaC::ex& e) {
  std::string s = expr::print(e);
  return s.size() > 80 ? s.substr(0, 77) + "..." : s;
}

class Checker {
 public:
  explicit Checker(Model& m) : m_(m) {}

  void shape(const spec::Matrix& mat, std::size_t rows, std::size_t cols, const std::string& why) {
    if (mat.nrows() != rows || mat.ncols() != cols)
      throw errors::matrix_shape(mat.where, fmt::format("'{}' must be {}x{} ({}), not {}x{}",
                                                        mat.name, rows, cols, why, mat.nrows(),
                                                        mat.ncols()));
  }

  const SourceLocation& entry_loc(const spec::Matrix& mat, std::size_t i, std::size_t j) {
    return mat.rows[i][j].where;
  }

  void skew(const spec::Matrix& mat) {
    for (std::size_t i = 0; i < mat.nrows(); ++i)
      for (std::size_t j = i; j < mat.ncols(); ++j) {
        GiNaC::ex s = mat.rows[i][j].value + mat.rows[j][i].value;
        if (!expr::vanishes(s))
          throw errors::not_skew(entry_loc(mat, i, j), mat.name, i + 1, j + 1,
                                 str(GiNaC::normal(s)));
      }
  }

  void symmetric(const spec::Matrix& mat) {
    for (std::size_t i = 0; i < mat.nrows(); ++i)
      for (std::size_t j = i + 1; j < mat.ncols(); ++j) {
        GiNaC::ex d = mat.rows[i][j].value - mat.rows[j][i].value;
        if (!expr::vanishes(d))
          throw errors::not_symmetric(entry_loc(mat, i, j), mat.name, i + 1, j + 1,
                                      str(GiNaC::normal(d)));
      }
  }

  // Symmetry of a derived matrix (M_d from Md_Minv), reported at `where`.
  void symmetric(const GiNaC::matrix& mat, const std::string& name, const SourceLocation& where) {
    for (unsigned i = 0; i < mat.rows(); ++i)
      for (unsigned j = i + 1; j < mat.cols(); ++j) {
        GiNaC::ex d = mat(i, j) - mat(j, i);
        if (!expr::vanishes(d))
          throw errors::not_symmetric(where, name, i + 1, j + 1, str(GiNaC::normal(d)),
                                      name + " = Md_Minv*M");
      }
  }

  // Positive semidefiniteness, decided numerically where possible.
  void psd(const spec::Matrix& mat) {
    GiNaC::matrix a = mat.to_ginac();
    bool state_dep = false;
    for (unsigned i = 0; i < a.rows(); ++i)
      for (unsigned j = 0; j < a.cols(); ++j)
        if (expr::depends_on(a(i, j), m_.coordinates)) state_dep = true;
    if (state_dep && m_.equilibrium.empty()) {
      m_.diagnostics.warn("psd_undecided", mat.where,
                          fmt::format("'{}' depends on the states and no equilibrium is given; "
                                      "positive semidefiniteness was not checked",
                                      mat.name));
      return;
    }
    GiNaC::exmap point = m_.parameter_values;
    for (const auto& [s, v] : m_.equilibrium) point[s] = v.subs(m_.parameter_values);
    std::vector<std::vector<double>> num(a.rows(), std::vector<double>(a.cols()));
    for (unsigned i = 0; i < a.rows(); ++i)
      for (unsigned j = 0; j < a.cols(); ++j) {
        auto v = expr::evaluate(a(i, j), point);
        if (!v || !std::isfinite(*v)) {
          m_.diagnostics.warn("psd_undecided", mat.where,
                              fmt::format("'{}' could not be evaluated {} (a parameter without a "
                                          "value?); positive semidefiniteness was not checked",
                                          mat.name, state_dep ? "at the equilibrium" : "at the parameter values"));
          return;
        }
        num[i][j] = *v;
      }
    double scale = 1;
    for (const auto& r : num)
      for (double x : r) scale = std::max(scale, std::abs(x));
    double lmin = min_eigenvalue(num);
    if (lmin < -1e-9 * scale)
      throw errors::not_psd(mat.where, mat.name,
                            state_dep ? "at the equilibrium" : "at the parameter values",
                            fmt::format("it has the eigenvalue {:.6g}", lmin));
  }

  void full_column_rank(const spec::Matrix& mat) {
    unsigned r = expr::rank(mat.to_ginac());
    if (r < mat.ncols())
      throw errors::rank_deficient(mat.where, mat.name, static_cast<unsigned>(mat.ncols()), r);
  }

  void only_q(const spec::Expr& e, const std::string& what) {
    if (expr::depends_on(e.value, m_.spec.p))
      throw errors::state_dependent(e.where, fmt::format("'{}' must depend on q only, not on the momenta", what));
  }

  void only_q(const spec::Matrix& mat) {
    for (const auto& row : mat.rows)
      for (const auto& e : row) only_q(e, mat.name);
  }

 private:
  Model& m_;
};

void build_pch(Model& m, Checker& c) {
  const spec::Spec& s = m.spec;
  const std::size_t n = s.states.size();
  const std::string square = "one row and column per state";
  c.shape(s.J, n, n, square);
  c.shape(s.R, n, n, square);
  if (s.g.nrows() != n || s.g.ncols() > n)
    throw errors::matrix_shape(s.g.where, fmt::format("'g' must be {}xm with m <= {} (one row per state), not {}x{}",
                                                      n, n, s.g.nrows(), s.g.ncols()));
  c.skew(s.J);
  c.symmetric(s.R);
  c.psd(s.R);
  c.full_column_rank(s.g);
  m.H = expr::split_positive_powers(s.H.value, s.positive);
  m.J = s.J.to_ginac();
  m.R = s.R.to_ginac();
  m.g = s.g.to_ginac();
  if (s.J_d) {
    c.shape(*s.J_d, n, n, square);
    c.skew(*s.J_d);
    m.J_d = s.J_d->to_ginac();
  } else {
    m.J_d = m.J;
  }
  if (s.R_d) {
    c.shape(*s.R_d, n, n, square);
    c.symmetric(*s.R_d);
    c.psd(*s.R_d);
    m.R_d = s.R_d->to_ginac();
  } else {
    m.R_d = m.R;
  }
}

void build_mechanical(Model& m, Checker& c) {
  const spec::Spec& s = m.spec;
  const std::size_t n = s.q.size();
  const std::string square = "one row and column per coordinate";
  c.shape(s.M, n, n, square);
  if (s.G.nrows() != n || s.G.ncols() > n)
    throw errors::matrix_shape(s.G.where, fmt::format("'G' must be {}xm with m <= {} (one row per coordinate), not {}x{}",
                                                      n, n, s.G.nrows(), s.G.ncols()));
  c.only_q(s.M);
  c.only_q(s.G);
  c.only_q(s.V, "V");
  c.symmetric(s.M);
  m.M = s.M.to_ginac();
  if (expr::vanishes(m.M.determinant())) throw errors::singular(s.M.where, "M");
  c.full_column_rank(s.G);
  m.G = s.G.to_ginac();
  m.V = expr::split_positive_powers(s.V.value, s.positive);
  GiNaC::matrix Minv = m.M.inverse();
  if (s.M_d) {
    c.shape(*s.M_d, n, n, square);
    c.only_q(*s.M_d);
    c.symmetric(*s.M_d);
    m.M_d = s.M_d->to_ginac();
    m.Md_Minv = m.M_d.mul(Minv);
    m.kinetic_shaping = true;
  } else if (s.Md_Minv) {
    c.shape(*s.Md_Minv, n, n, square);
    c.only_q(*s.Md_Minv);
    m.Md_Minv = s.Md_Minv->to_ginac();
    m.M_d = m.Md_Minv.mul(m.M);
    c.symmetric(m.M_d, "M_d", s.Md_Minv->where);
    m.kinetic_shaping = true;
  } else {
    m.M_d = m.M;
    m.Md_Minv = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(static_cast<unsigned>(n)));
  }
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      m.M_d(i, j) = GiNaC::normal(m.M_d(i, j));
      m.Md_Minv(i, j) = GiNaC::normal(m.Md_Minv(i, j));
    }
  const std::size_t inputs = s.G.ncols();
  if (s.Kv) {
    c.shape(*s.Kv, inputs, inputs, "one row and column per input");
    c.symmetric(*s.Kv);
    c.psd(*s.Kv);
    m.Kv = s.Kv->to_ginac();
  } else {
    m.Kv = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(static_cast<unsigned>(inputs)));
  }
}

void build_pde(Model& m) {
  const spec::Spec& s = m.spec;
  for (const auto& eq : s.equations)
    if (eq.coefficients.size() != s.variables.size())
      throw errors::matrix_shape(eq.where,
                                 fmt::format("the equation has {} coefficients, but there are {} variables",
                                             eq.coefficients.size(), s.variables.size()));
}

}  // namespace

Model build_model(const spec::Spec& s) {
  Model m;
  m.spec = s;
  m.coordinates = s.kind == spec::Kind::pch ? s.states
                  : s.kind == spec::Kind::mechanical ? s.q
                                                     : s.variables;
  for (const auto& p : s.parameters)
    if (p.value) m.parameter_values[p.symbol] = *p.value;
  for (const auto& a : s.equilibrium) m.equilibrium[a.symbol] = a.value.value;
  Checker c(m);
  switch (s.kind) {
    case spec::Kind::pch: build_pch(m, c); break;
    case spec::Kind::mechanical: build_mechanical(m, c); break;
    case spec::Kind::pde: build_pde(m); break;
  }
  return m;
}

}  // namespace idapbc::model
