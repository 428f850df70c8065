#include <gtest/gtest.h>

#include "idapbc/core/errors.hpp"

using namespace idapbc;

TEST(UserError, FormatHasPositionIdPathAndHint) {
  UserError e = errors::unknown_symbol({"specs/cart.yaml", 14, 7, "/design/J_d/2/0"}, "thta", "theta");
  EXPECT_EQ(e.format(),
            "specs/cart.yaml:14:7: error[unknown_symbol]: 'thta' is not declared "
            "(at /design/J_d/2/0); did you mean 'theta'?");
}

TEST(UserError, NoHintNoPath) {
  UserError e = errors::empty_spec({"a.yaml", 1, 1, ""});
  EXPECT_EQ(e.format(), "a.yaml:1:1: error[empty_spec]: the spec is empty");
}

// Issue 6 (fuzzing): a YAML key spanning lines made a diagnostic of several
// lines (tests/fuzz/spec/multiline_key.yaml).
TEST(UserError, Issue6ControlCharactersAreEscapedToOneLine) {
  UserError e = errors::unknown_key({"a.yaml", 5, 1, "/a\nb"}, "a\nb\tc\x01", "");
  EXPECT_EQ(e.format(), "a.yaml:5:1: error[unknown_key]: unknown key 'a\\nb\\tc\\x01' (at /a\\nb)");
}

TEST(Warning, Format) {
  Warning w{"psd_undecided", {"a.yaml", 3, 4, "/R"}, "not checked"};
  EXPECT_EQ(w.format(), "a.yaml:3:4: warning[psd_undecided]: not checked (at /R)");
}

// Issue 12: the diagnostics of the command line come from factories too.
TEST(CliError, UsageIsLocatedAtTheProgram) {
  EXPECT_EQ(errors::command_line("The following argument was not expected: --bogus").format(),
            "idapbc: error[usage]: The following argument was not expected: --bogus; "
            "see 'idapbc --help'");
  EXPECT_EQ(errors::not_a_number("--x0", "a").format(),
            "idapbc: error[usage]: --x0: 'a' is not a number");
  EXPECT_EQ(errors::x0_size(6, 2).format(),
            "idapbc: error[usage]: --x0 needs 6 values, one per state, not 2");
  EXPECT_EQ(errors::no_spec_files().format(),
            "idapbc: error[usage]: batch: no spec files (*.yaml, *.yml, *.json) found");
}

TEST(CliError, CannotWrite) {
  EXPECT_EQ(errors::cannot_write({"out/r.json", 0, 0, ""}, "the output file").format(),
            "out/r.json: error[io]: cannot write the output file");
  EXPECT_EQ(errors::cannot_write({"r.xml", 0, 0, ""}, "the JUnit file").format(),
            "r.xml: error[io]: cannot write the JUnit file");
}

TEST(CliError, NoController) {
  EXPECT_EQ(errors::no_complete_solution("partial"),
            "the matching PDEs have no complete solution (status partial)");
  EXPECT_EQ(errors::no_controller({"maglev.yaml", 0, 0, ""}, "no Phi makes x* a strict minimum")
                .format(),
            "maglev.yaml: error[no_controller]: no controller to emit: no Phi makes x* a strict "
            "minimum");
  EXPECT_EQ(errors::nothing_to_simulate({"a.yaml", 0, 0, ""}, errors::no_complete_solution("unsolved"))
                .format(),
            "a.yaml: error[no_controller]: nothing to simulate: the matching PDEs have no complete "
            "solution (status unsolved)");
}

TEST(CliError, TimeAndMemoryLimits) {
  const SourceLocation spec{"a.yaml", 0, 0, ""};
  EXPECT_EQ(errors::time_limit(spec, 60).format(),
            "a.yaml: error[timeout]: the time limit of 60 s was reached; nothing is reported that "
            "was not verified");
  EXPECT_EQ(errors::time_limit_in_stage(spec, 60, "kinetic-energy matching").format(),
            "a.yaml: error[timeout]: the time limit of 60 s was reached in the kinetic-energy "
            "matching stage; what was found before it is reported");
  EXPECT_EQ(errors::time_limit_before_simulation(spec, 0.5, "solution").format(),
            "a.yaml: error[timeout]: the time limit of 0.5 s was reached in the solution stage, "
            "before the simulation");
  EXPECT_EQ(errors::time_limit_in_simulation(spec, 2.25).format(),
            "a.yaml: error[timeout]: the time limit of 2.25 s was reached during the simulation");
  EXPECT_EQ(errors::memory_limit(spec, 16).format(),
            "a.yaml: error[memory]: the memory limit of 16 MiB was reached; nothing is reported "
            "that was not verified");
}

TEST(CliError, InternalErrorIsNotAUserError) {
  EXPECT_EQ(errors::internal_error("internal error: x (a.cpp:3)"),
            "idapbc: internal error (please report): internal error: x (a.cpp:3)");
}
