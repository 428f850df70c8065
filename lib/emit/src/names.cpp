// The words for Status, Evidence, Stage, RegionLimit and simulate::Start (see names.hpp).
#include "idapbc/emit/names.hpp"

#include "idapbc/control/control.hpp"
#include "idapbc/simulate/simulate.hpp"

namespace idapbc::emit {

std::string_view name(Status s) {
  switch (s) {
    case Status::derived: return "derived";
    case Status::solved: return "solved";
    case Status::partial: return "partial";
    case Status::incompatible: return "incompatible";
    case Status::unsolved: return "unsolved";
  }
  return "unknown";
}

std::string_view name(Evidence e) {
  switch (e) {
    case Evidence::none: return "none";
    case Evidence::symbolic: return "symbolic";
    case Evidence::numeric: return "numeric";
    case Evidence::numeric_at_values: return "numeric at the parameter values";
  }
  return "unknown";
}

std::string_view name(Stage s) {
  switch (s) {
    case Stage::none: return "none";
    case Stage::kinetic: return "kinetic-energy matching";
    case Stage::solve: return "solution";
    case Stage::controller: return "controller";
    case Stage::simulate: return "simulation";
  }
  return "unknown";
}

std::string_view name(control::RegionLimit l) {
  using control::RegionLimit;
  switch (l) {
    case RegionLimit::sampling_box: return "sampling box";
    case RegionLimit::critical_point: return "another critical point";
    case RegionLimit::not_increasing: return "H_d not increasing along a ray";
    case RegionLimit::M_d: return "M_d nearly singular";
    case RegionLimit::denominator: return "denominator near zero";
    case RegionLimit::logarithm: return "logarithm argument near zero";
    case RegionLimit::root: return "root argument near zero";
    case RegionLimit::assume: return "assume";
    case RegionLimit::non_finite: return "H_d not finite";
  }
  return "unknown";
}

std::string_view name(simulate::Start s) {
  switch (s) {
    case simulate::Start::perturbation: return "perturbation";
    case simulate::Start::given: return "x0";
    case simulate::Start::region_boundary: return "region_boundary";
  }
  return "unknown";
}

}  // namespace idapbc::emit
