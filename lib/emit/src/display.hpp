// LaTeX displays that fit the page (internal to the emitters).
//
// An equation whose printed right side is wider than a line is broken at the signs of its
// sums, inner sums opened with \Bigl( ... \Bigr) so that they can break too, inside an aligned
// split (the equation number stays with it). What cannot break (a long denominator, the
// argument of a function, a wide matrix entry) is named A_1, A_2, ... and defined after the
// equation, broken the same way. Widths are estimates in units of about one math glyph.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "idapbc/expr/print.hpp"
#include "idapbc/expr/symbol_table.hpp"

namespace idapbc::emit {

class Displays {
 public:
  // `names`: the spec's LaTeX spellings; `table`: its symbol table (the names A_k never clash).
  Displays(const expr::TexNames& names, const expr::SymbolTable& table, double line = 56);

  // One display each: "lhs = rhs"; "lhs rel rhs"; "part_1 = part_2 = ..." (LaTeX parts, a
  // Pfaffian system). Numbered (equation) or not (equation*), a split when it breaks.
  std::string equation(const std::string& lhs, const GiNaC::ex& rhs, bool numbered = true);
  std::string relation(const GiNaC::ex& lhs, const std::string& rel, const GiNaC::ex& rhs, bool numbered = true);
  std::string chain(const std::vector<std::string>& parts, bool numbered = true);
  // \frac{top}{bottom}, and a matrix entry, with what is too wide named.
  std::string fraction(const std::string& top, const GiNaC::ex& bottom);
  std::string entry(const GiNaC::ex& e);
  // The definitions of the names introduced so far ("where" and one display each), emptied.
  std::string where();

  std::string tex(const GiNaC::ex& e) const { return expr::print_latex(e, names_); }
  // A rough width of a piece of LaTeX math, in glyphs.
  static double width(const std::string& tex);
  const expr::TexNames& names() const { return names_; }

 private:
  struct Piece {
    std::string tex;
    bool break_before = false;  // a line may start here
  };
  std::vector<Piece> pieces(const GiNaC::ex& e);
  void append(std::vector<Piece>& out, const GiNaC::ex& e);
  GiNaC::ex named(const GiNaC::ex& e);  // a new A_k standing for e
  std::vector<std::string> lines(const std::vector<Piece>& ps, double first);
  std::string display(const std::vector<Piece>& ps, bool numbered);

  expr::TexNames names_;
  expr::SymbolTable table_;
  double line_;
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> pending_;
  std::size_t next_ = 1;
};

}  // namespace idapbc::emit
