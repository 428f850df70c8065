// The whole pipeline, one straight list of stages (the one place they meet).
#pragma once

#include "idapbc/core/status.hpp"
#include "idapbc/emit/emit.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::pipeline {

// spec -> model -> matching PDEs -> Pfaffian systems. Throws UserError.
pfaffian::Pfaffian run_pdes(const spec::SourceText& source);

struct Solved {
  solution::Solution solution;
  std::optional<control::Controller> controller;
  Stage limit = Stage::none;  // the stage that reached the time limit, if any
  // 0-style verdict: solved and verified, and x* assigned where the spec gives one.
  bool complete(bool controller_stage) const;
};

// ... -> first integrals -> solution and verification -> controller.
// With `controller` false, stops after the solution stage. `expire_at` (for tests of the time
// limit) starts that stage with its deadline already passed: Stage::kinetic or Stage::solve
// for the solution stage (the kinetic-energy matching comes first in mechanical specs),
// Stage::controller for the controller.
Solved run_solve(const spec::SourceText& source, const Deadline& deadline, bool controller = true,
                 Stage expire_at = Stage::none);

}  // namespace idapbc::pipeline
