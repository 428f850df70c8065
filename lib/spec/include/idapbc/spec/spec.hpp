// The spec stage: a YAML or JSON system spec read into typed data, every
// expression parsed against one symbol table and carrying its location.
//
// Public: read_source (file or "-" for stdin, with size limits), read_spec
// (structure, names, expressions; shapes and matrix properties are the
// model stage's job). The contract is SPEC.md.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "idapbc/core/error.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/symbol_table.hpp"

namespace idapbc::spec {

enum class Kind { pch, mechanical, pde };
// "port-Hamiltonian", "mechanical", "pde"
std::string describe(Kind kind);
// "pch", "mechanical", "pde" (as in the JSON output)
std::string id(Kind kind);

struct Expr {
  GiNaC::ex value;
  SourceLocation where;
};

struct Matrix {
  std::string name;  // as in the spec: "J_d"
  std::vector<std::vector<Expr>> rows;
  SourceLocation where;
  std::size_t nrows() const { return rows.size(); }
  std::size_t ncols() const { return rows.empty() ? 0 : rows[0].size(); }
  GiNaC::matrix to_ginac() const;
};

struct Parameter {
  std::string name;
  GiNaC::symbol symbol;
  std::optional<GiNaC::numeric> value;  // null in the spec: no value
  SourceLocation where;
};

struct UnknownFunction {
  std::string name;
  std::vector<GiNaC::symbol> arguments;
  SourceLocation where;
};

struct Equation {
  std::vector<Expr> coefficients;
  Expr rhs;
  SourceLocation where;
};

struct Assignment {
  GiNaC::symbol symbol;
  Expr value;
};

struct Text {
  std::string text;
  SourceLocation where;
};

// A parameter the tool may choose (design.tune), in [lo, hi].
struct Tuned {
  GiNaC::symbol symbol;  // a declared parameter
  GiNaC::numeric lo, hi;
  SourceLocation where;
};

struct Expect {
  std::optional<std::string> status;
  std::optional<int> invariants;
  std::optional<bool> assignable;  // equilibrium.assignable (the controller's certificate)
};

struct Spec {
  std::string file;
  SourceLocation where;  // the document root
  std::string name, title, source;
  Kind kind = Kind::pch;
  expr::SymbolTable symbols;
  std::vector<Parameter> parameters;
  std::vector<GiNaC::symbol> positive, nonzero;
  std::vector<UnknownFunction> unknowns;
  std::vector<std::pair<std::string, Expr>> lets;
  expr::TexNames latex;  // name -> its LaTeX spelling (the `latex:` map)

  // Kind pch: dx/dt = (J - R) grad H + g u, design J_d, R_d.
  std::vector<GiNaC::symbol> states;
  Expr H;
  Matrix J, R, g;
  std::optional<Matrix> J_d, R_d;

  // Kind mechanical: q, p, M(q), V(q), G(q), design M_d or Md_Minv, Kv.
  std::vector<GiNaC::symbol> q, p;
  Matrix M, G;
  Expr V;
  std::optional<Matrix> M_d, Md_Minv, Kv;

  // Kind pde: sum_i P_i du/dx_i = R, one or several equations.
  std::vector<GiNaC::symbol> variables;
  GiNaC::symbol unknown;
  std::vector<Equation> equations;
  SourceLocation equations_where;

  // Design choices common to the kinds.
  std::vector<Assignment> equilibrium;
  SourceLocation equilibrium_where;
  std::optional<Text> Phi;
  std::vector<Tuned> tune;              // in the order written
  std::optional<GiNaC::numeric> kappa;  // the default Phi's quadratic weight, if fixed
  SourceLocation kappa_where;
  Expect expect;
};

struct SourceText {
  std::string file;  // as given; "<stdin>" for "-"
  std::string text;
};

// Reads a spec file ("-": standard input). Refuses files over 1 MiB.
SourceText read_source(const std::string& path);

// Reads and checks the structure of a spec. Throws UserError.
Spec read_spec(const SourceText& source);

}  // namespace idapbc::spec
