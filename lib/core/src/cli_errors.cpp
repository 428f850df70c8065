// The wording of the diagnostics of the command line (apps/idapbc).
#include <fmt/format.h>

#include "idapbc/core/errors.hpp"

namespace idapbc::errors {

namespace {
const Loc program{"idapbc", 0, 0, ""};
}  // namespace

UserError command_line(std::string_view what) {
  return {"usage", program, std::string(what), "see 'idapbc --help'"};
}
UserError not_a_number(std::string_view option, std::string_view item) {
  return {"usage", program, fmt::format("{}: '{}' is not a number", option, item)};
}
UserError x0_size(std::size_t expected, std::size_t got) {
  return {"usage", program,
          fmt::format("--x0 needs {} values, one per state, not {}", expected, got)};
}
UserError no_spec_files() {
  return {"usage", program, "batch: no spec files (*.yaml, *.yml, *.json) found"};
}
UserError cannot_write(const Loc& l, std::string_view what) {
  return {"io", l, fmt::format("cannot write {}", what)};
}

std::string no_complete_solution(std::string_view status) {
  return fmt::format("the matching PDEs have no complete solution (status {})", status);
}
UserError no_controller(const Loc& l, std::string_view why) {
  return {"no_controller", l, fmt::format("no controller to emit: {}", why)};
}
UserError nothing_to_simulate(const Loc& l, std::string_view why) {
  return {"no_controller", l, fmt::format("nothing to simulate: {}", why)};
}

UserError no_region(const Loc& l, std::string_view why) {
  return {"no_region", l, fmt::format("--from-region: no region-of-attraction estimate to start from: {}", why)};
}

UserError time_limit(const Loc& l, double seconds) {
  return {"timeout", l,
          fmt::format("the time limit of {} s was reached; nothing is reported that was not "
                      "verified",
                      seconds)};
}
UserError time_limit_in_stage(const Loc& l, double seconds, std::string_view stage) {
  return {"timeout", l,
          fmt::format("the time limit of {} s was reached in the {} stage; what was found "
                      "before it is reported",
                      seconds, stage)};
}
UserError time_limit_before_simulation(const Loc& l, double seconds, std::string_view stage) {
  return {"timeout", l,
          fmt::format("the time limit of {} s was reached in the {} stage, before the simulation",
                      seconds, stage)};
}
UserError time_limit_in_simulation(const Loc& l, double seconds) {
  return {"timeout", l,
          fmt::format("the time limit of {} s was reached during the simulation", seconds)};
}
UserError memory_limit(const Loc& l, double mib) {
  return {"memory", l,
          fmt::format("the memory limit of {} MiB was reached; nothing is reported that was not "
                      "verified",
                      mib)};
}

std::string internal_error(std::string_view what) {
  return fmt::format("idapbc: internal error (please report): {}", what);
}

}  // namespace idapbc::errors
