// libFuzzer target: the expression parser on arbitrary text.
//
// The symbol table declares what a small port-Hamiltonian spec would: three
// states, two parameters, a `let` and an unknown function of two states
// (tests/fuzz/replay.py wraps regression inputs into the same spec). A
// UserError is the expected outcome for bad input; its diagnostic must be
// one line located inside the expression. Any other exception, a crash, a
// leak, undefined behaviour or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "diagnostic.hpp"
#include "idapbc/expr/parse.hpp"

namespace {

const idapbc::SourceLocation kWhere{"fuzz.yaml", 4, 5, "/H"};

idapbc::expr::SymbolTable make_table() {
  using idapbc::expr::NameKind;
  idapbc::expr::SymbolTable t;
  const idapbc::SourceLocation decl{kWhere.file, 1, 1, ""};
  GiNaC::symbol x1 = t.declare_symbol("x1", NameKind::state, decl);
  t.declare_symbol("x2", NameKind::state, decl);
  t.declare_symbol("x3", NameKind::state, decl);
  GiNaC::symbol a = t.declare_symbol("a", NameKind::parameter, decl);
  t.declare_symbol("b", NameKind::parameter, decl);
  t.declare_let("c", a * x1, decl);
  t.declare_function("f", 2, decl);
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const idapbc::expr::SymbolTable table = make_table();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    GiNaC::ex e = idapbc::expr::parse(text, table, kWhere);
    (void)e;
  } catch (const idapbc::UserError& e) {
    idapbc::fuzz::check_diagnostic(e, kWhere.file, kWhere.line, kWhere.path);
  }
  return 0;
}
