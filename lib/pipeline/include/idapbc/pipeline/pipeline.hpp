// The whole pipeline, one straight list of stages (the one place they meet).
#pragma once

#include "idapbc/emit/emit.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::pipeline {

// spec -> model -> matching PDEs -> Pfaffian systems. Throws UserError.
pfaffian::Pfaffian run_pdes(const spec::SourceText& source);

}  // namespace idapbc::pipeline
