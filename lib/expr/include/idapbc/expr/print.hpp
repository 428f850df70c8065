// A canonical printer: the same expression prints the same way in every
// run. GiNaC orders terms by hash values that depend on where its type
// descriptors land in memory, so its own output changes from run to run;
// here sums are sorted by degree, then naturally by text (x2 before x10),
// and factors by text.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace idapbc::expr {

enum class Style { input, latex };

// The expression in the spec's input syntax (parses back) or in LaTeX.
std::string print(const GiNaC::ex& e, Style style = Style::input);

// True when the canonical form of `e` starts with a minus sign.
bool leading_minus(const GiNaC::ex& e);

}  // namespace idapbc::expr
