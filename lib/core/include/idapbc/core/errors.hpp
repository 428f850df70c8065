// The wording of every diagnostic, one named factory per case, so each
// message lives in one place and tests can pin it.
#pragma once

#include <string>
#include <string_view>

#include "idapbc/core/error.hpp"

namespace idapbc::errors {

using Loc = SourceLocation;

// Input files
UserError cannot_read(const Loc&, std::string_view reason);
UserError input_too_large(const Loc&, std::size_t bytes, std::size_t limit);
UserError expanded_too_large(const Loc&, std::size_t limit);  // YAML aliases
UserError empty_spec(const Loc&);
UserError syntax(const Loc&, std::string_view what);  // YAML/JSON syntax
UserError json_syntax(const Loc&, std::string_view what);  // a .json file, strictly
UserError yaml_tab(const Loc&);  // a tab in YAML indentation
UserError nesting_too_deep(const Loc&, int limit);

// Document structure
UserError wrong_type(const Loc&, std::string_view key, std::string_view expected,
                     std::string_view got);
UserError missing_key(const Loc&, std::string_view key);
UserError unknown_key(const Loc&, std::string_view key, std::string_view suggestion);
UserError duplicate_key(const Loc&, std::string_view key, int first_line);
UserError not_a_state(const Loc&, std::string_view name, std::string_view is_what);
UserError key_not_allowed(const Loc&, std::string_view key, std::string_view kind);
UserError missing_kind(const Loc&);
UserError conflicting_kind(const Loc&, std::string_view first, std::string_view second);
UserError bad_value(const Loc&, std::string_view what);
UserError conflicting_design(const Loc&, std::string_view first, std::string_view second);

// Names
UserError bad_name(const Loc&, std::string_view name);
UserError reserved_name(const Loc&, std::string_view name);
UserError duplicate_name(const Loc&, std::string_view name, std::string_view as_what,
                         const Loc& first);
UserError parameter_not_numeric(const Loc&, std::string_view name);

// Expressions
UserError expr_syntax(const Loc&, std::string_view what);
UserError unknown_symbol(const Loc&, std::string_view name, std::string_view suggestion);
UserError unknown_function(const Loc&, std::string_view name, std::string_view suggestion);
UserError not_a_function(const Loc&, std::string_view name);
UserError missing_arguments(const Loc&, std::string_view name);
UserError arity(const Loc&, std::string_view name, unsigned expected, unsigned got);
UserError division_by_zero(const Loc&);
UserError undefined_value(const Loc&, std::string_view what);
UserError exponent_too_large(const Loc&, std::string_view exponent, int limit);
UserError expression_too_deep(const Loc&, int limit);
UserError expression_too_large(const Loc&, std::size_t limit);
UserError expression_too_long(const Loc&, std::size_t limit);
UserError number_too_long(const Loc&, std::size_t limit);

// Model checks
UserError matrix_shape(const Loc&, std::string_view what);
UserError not_skew(const Loc&, std::string_view matrix, int i, int j, std::string_view sum);
// `shown` names the matrix in the message when it differs from `matrix`.
UserError not_symmetric(const Loc&, std::string_view matrix, int i, int j,
                        std::string_view diff, std::string_view shown = {});
UserError not_psd(const Loc&, std::string_view matrix, std::string_view where,
                  std::string_view detail);
UserError rank_deficient(const Loc&, std::string_view matrix, unsigned expected,
                         unsigned got);
UserError singular(const Loc&, std::string_view matrix);
UserError state_dependent(const Loc&, std::string_view what);

// Design choices checked after solving
UserError phi_arguments(const Loc&, std::string_view names, std::string_view allowed);
UserError no_value(const Loc&, std::string_view parameter);  // simulation

// The command line (apps/idapbc; lib/core/src/cli_errors.cpp). Usage errors
// are located at the program ("idapbc: error[usage]: ..."); the others at
// the spec or the file written. The exit code of each is main's to choose.
UserError command_line(std::string_view what);  // what CLI11 rejected
UserError not_a_number(std::string_view option, std::string_view item);
UserError x0_size(std::size_t expected, std::size_t got);
UserError no_spec_files();  // batch
UserError cannot_write(const Loc&, std::string_view what);  // "the output file"
// Why no controller was chosen when the matching PDEs are not all solved.
std::string no_complete_solution(std::string_view status);
UserError no_controller(const Loc&, std::string_view why);
UserError nothing_to_simulate(const Loc&, std::string_view why);
UserError no_region(const Loc&, std::string_view why);  // simulate --from-region
UserError time_limit(const Loc&, double seconds);  // the watchdog
UserError time_limit_in_stage(const Loc&, double seconds, std::string_view stage);
UserError time_limit_before_simulation(const Loc&, double seconds, std::string_view stage);
UserError time_limit_in_simulation(const Loc&, double seconds);
UserError memory_limit(const Loc&, double mib);
// A bug in idapbc (an InternalError or any other exception): not a UserError.
std::string internal_error(std::string_view what);

}  // namespace idapbc::errors
