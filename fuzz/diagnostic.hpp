// The property both fuzz targets check on the expected outcome, a
// UserError: its diagnostic is one line "FILE:LINE:COL: error[ID]: ..."
// with a real position. A violation aborts, which libFuzzer reports.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "idapbc/core/error.hpp"

namespace idapbc::fuzz {

// `path`: the required path inside the spec; empty: any.
inline void check_diagnostic(const UserError& e, const std::string& file, int first_line,
                             const std::string& path = {}) {
  const std::string text = e.format();
  const SourceLocation& w = e.where();
  bool ok = w.file == file && w.line >= first_line && w.column >= 1 && !e.id().empty() &&
            (path.empty() || w.path == path) && text.rfind(file + ":", 0) == 0 &&
            text.find("error[" + e.id() + "]: ") != std::string::npos &&
            text.find('\n') == std::string::npos;
  if (!ok) {
    std::fprintf(stderr, "malformed diagnostic: %s\n", text.c_str());
    std::abort();
  }
}

}  // namespace idapbc::fuzz
