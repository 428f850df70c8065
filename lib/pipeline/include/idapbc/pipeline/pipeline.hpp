// The whole pipeline, one straight list of stages (the one place they meet).
#pragma once

#include "idapbc/emit/emit.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::pipeline {

// spec -> model -> matching PDEs -> Pfaffian systems. Throws UserError.
pfaffian::Pfaffian run_pdes(const spec::SourceText& source);

struct Solved {
  solution::Solution solution;
  std::optional<control::Controller> controller;
};

// ... -> first integrals -> solution and verification -> controller.
// With `controller` false, stops after the solution stage.
Solved run_solve(const spec::SourceText& source, const Deadline& deadline, bool controller = true);

}  // namespace idapbc::pipeline
