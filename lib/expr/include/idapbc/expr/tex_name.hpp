// LaTeX spelling of identifiers: x1 -> x_{1}, theta -> \theta, lambda3 -> \lambda_{3}.
#pragma once

#include <string>

namespace idapbc::expr {

std::string tex_name(const std::string& name);

}  // namespace idapbc::expr
