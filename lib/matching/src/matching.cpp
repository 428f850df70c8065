// Model -> matching PDEs (see matching.hpp).
#include <fmt/format.h>

#include "idapbc/expr/algebra.hpp"
#include "idapbc/matching/matching.hpp"

namespace idapbc::matching {

namespace {

GiNaC::matrix gradient(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& x) {
  GiNaC::matrix g(static_cast<unsigned>(x.size()), 1);
  for (unsigned i = 0; i < x.size(); ++i) g(i, 0) = f.diff(x[i]);
  return g;
}

// Adds the PDE of one row unless it is 0 = 0; warns on 0 = nonzero.
void add_row(Matching& out, std::vector<GiNaC::ex> row, std::string origin) {
  expr::clean_row(row);
  bool all_zero = true;
  for (std::size_t j = 0; j + 1 < row.size(); ++j)
    if (!expr::vanishes(row[j])) all_zero = false;
  if (all_zero) {
    if (expr::vanishes(row.back())) return;
    out.model.diagnostics.warn(
        "no_matching", out.model.spec.where,
        fmt::format("{} reduces to 0 = nonzero: no energy function matches this design", origin));
  }
  Pde p;
  p.unknown = out.unknown;
  p.variables = out.model.coordinates;
  p.coefficients.assign(row.begin(), row.end() - 1);
  p.rhs = row.back();
  p.origin = std::move(origin);
  out.pdes.push_back(std::move(p));
}

void derive_pch(Matching& out) {
  const model::Model& m = out.model;
  const auto& x = m.coordinates;
  out.annihilator = left_annihilator(m.g);
  const GiNaC::matrix Fd = m.J_d.sub(m.R_d);
  const GiNaC::matrix lhs = out.annihilator.mul(Fd);
  const GiNaC::matrix rhs = out.annihilator.mul(m.J.sub(m.R).sub(Fd)).mul(gradient(m.H, x));
  for (unsigned i = 0; i < lhs.rows(); ++i) {
    std::vector<GiNaC::ex> row;
    for (unsigned j = 0; j < lhs.cols(); ++j) row.push_back(lhs(i, j));
    row.push_back(rhs(i, 0));
    add_row(out, std::move(row), fmt::format("row {} of g_perp (J_d - R_d) grad H_a = g_perp ((J - R) - (J_d - R_d)) grad H", i + 1));
  }
}

void derive_potential(Matching& out) {
  const model::Model& m = out.model;
  out.annihilator = left_annihilator(m.G);
  const GiNaC::matrix lhs = out.annihilator.mul(m.Md_Minv);
  const GiNaC::matrix rhs = out.annihilator.mul(gradient(m.V, m.coordinates));
  for (unsigned i = 0; i < lhs.rows(); ++i) {
    std::vector<GiNaC::ex> row;
    for (unsigned j = 0; j < lhs.cols(); ++j) row.push_back(lhs(i, j));
    row.push_back(rhs(i, 0));
    add_row(out, std::move(row), fmt::format("row {} of G_perp M_d M^-1 grad V_d = G_perp grad V (potential energy)", i + 1));
  }
}

void derive_pde(Matching& out) {
  const auto& eqs = out.model.spec.equations;
  for (std::size_t i = 0; i < eqs.size(); ++i) {
    std::vector<GiNaC::ex> row;
    for (const auto& c : eqs[i].coefficients) row.push_back(c.value);
    row.push_back(eqs[i].rhs.value);
    add_row(out, std::move(row), fmt::format("equation {}", i + 1));
  }
}

}  // namespace

Matching derive_matching(const model::Model& model) {
  Matching out;
  out.model = model;
  switch (model.spec.kind) {
    case spec::Kind::pch:
      out.unknown = out.model.spec.symbols.internal_symbol("H_a");
      derive_pch(out);
      break;
    case spec::Kind::mechanical:
      out.unknown = out.model.spec.symbols.internal_symbol("V_d");
      derive_potential(out);
      break;
    case spec::Kind::pde:
      out.unknown = model.spec.unknown;
      derive_pde(out);
      break;
  }
  return out;
}

}  // namespace idapbc::matching
