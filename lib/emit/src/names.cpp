// The words for Status, Evidence and Stage (see names.hpp).
#include "idapbc/emit/names.hpp"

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

}  // namespace idapbc::emit
