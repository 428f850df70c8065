// An expression in LaTeX (the documents are in paper.cpp).
#include <fmt/format.h>

#include <sstream>

#include "idapbc/emit/emit.hpp"
#include "idapbc/expr/print.hpp"
#include "idapbc/expr/tex_name.hpp"

namespace idapbc::emit {

std::string to_latex(const GiNaC::ex& e) { return expr::print(e, expr::Style::latex); }

}  // namespace idapbc::emit
