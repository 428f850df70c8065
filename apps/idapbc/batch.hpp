// idapbc batch: every spec in its own process (GiNaC is not thread-safe),
// a progress line per spec, a summary table, JUnit XML, and the specs'
// `expect:` blocks checked. No mathematics here.
#pragma once

#include <string>
#include <vector>

namespace idapbc::cli {

struct BatchOptions {
  std::vector<std::string> inputs;  // directories (searched recursively) and files
  unsigned jobs = 0;                // 0: one per core
  double timeout = 60;              // per spec, passed to `idapbc solve`
  std::string junit;                // JUnit XML file, if any
  std::string self;                 // this executable
};

// Returns the exit code: 0 if every spec met its expectation, 1 otherwise,
// 2 for bad usage (no specs found).
int run_batch(const BatchOptions& o);

}  // namespace idapbc::cli
