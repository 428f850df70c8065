// A canonical printer: the same expression prints the same way in every
// run. GiNaC orders terms by hash values that depend on where its type
// descriptors land in memory, so its own output changes from run to run;
// here sums are sorted by degree, then naturally by text (x2 before x10),
// and factors by text.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace idapbc::expr {

// input: the spec's syntax (parses back); latex; and source code for the
// code emitters: c (doubles, pow, fabs), python (NumPy: np.sin, **),
// matlab (Octave/MATLAB scalars: ^, pi).
enum class Style { input, latex, c, python, matlab };

// The expression in the given style.
std::string print(const GiNaC::ex& e, Style style = Style::input);
// LaTeX with some names spelled as given (the spec's `latex:` map: name -> LaTeX); the others
// as tex_name spells them (x1 -> x_{1}, theta -> \theta).
using TexNames = std::map<std::string, std::string>;
std::string print_latex(const GiNaC::ex& e, const TexNames& names);
// For layouts that break a printed sum across lines: its terms in the order print_latex writes
// them, each as (negative, the term without its sign); and a term's sign as the printer splits
// it off (a sum factor with its canonical sign counts: -(a - b)*x).
std::vector<std::pair<bool, GiNaC::ex>> printed_terms(const GiNaC::ex& sum, const TexNames& names);
std::pair<bool, GiNaC::ex> printed_sign(const GiNaC::ex& e);
// "0, 1, -1/2": numbers in the input syntax, comma-separated.
std::string print_numbers(const std::vector<GiNaC::numeric>& v);

// True when the canonical form of `e` starts with a minus sign.
bool leading_minus(const GiNaC::ex& e);

}  // namespace idapbc::expr
