# Test suite: unit tests per module, golden tests over every shipped spec,
# error-case tests pinning exact diagnostics, CLI tests on the built binary.
find_package(GTest REQUIRED)
add_subdirectory(unit)

# The Python checks use Debian's interpreter, whose SymPy and PyYAML
# scripts/setup installs.
if(EXISTS /usr/bin/python3)
  set(IDAPBC_PYTHON /usr/bin/python3)
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(IDAPBC_PYTHON ${Python3_EXECUTABLE})
endif()
set(BIN $<TARGET_FILE:idapbc>)
set(SRC ${PROJECT_SOURCE_DIR})

# Golden: every shipped spec and every unseen system against an independent
# SymPy derivation.
file(GLOB shipped_specs ${SRC}/specs/*.yaml)
file(GLOB unseen_specs ${SRC}/tests/golden/unseen/*.yaml ${SRC}/tests/golden/unseen2/*.yaml
     ${SRC}/tests/golden/unseen3/*.yaml ${SRC}/tests/golden/unseen4/*.yaml)
# Designs where the controller's certificate must fail (issue 12): indefinite M_d, a saddle-
# making Phi, a nearly singular minimum. Checked like the others, and by batch (expect).
file(GLOB trust_specs ${SRC}/tests/golden/trust/*.yaml)
list(APPEND unseen_specs ${trust_specs})
foreach(spec IN LISTS shipped_specs unseen_specs)
  get_filename_component(stem ${spec} NAME_WE)
  add_test(NAME golden.${stem}
           COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_pdes.py --idapbc ${BIN} ${spec})
endforeach()
# Solutions: every answer substituted back by an independent SymPy/mpmath
# check (a wrong 'verified' claim fails), statuses against the specs' expect.
file(GLOB pde_specs ${SRC}/specs/pde/*.yaml)
file(GLOB probe_specs ${SRC}/tests/golden/probe/*.yaml)
foreach(spec IN LISTS shipped_specs pde_specs unseen_specs probe_specs)
  get_filename_component(stem ${spec} NAME_WE)
  add_test(NAME solve.${stem}
           COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_solution.py --idapbc ${BIN} ${spec})
endforeach()
# Issue 14: the kinetic-energy matching re-derived by SymPy for every returned M_d and J_2
# (mechanical specs), and its checker shown to reject mutants.
foreach(spec IN LISTS shipped_specs unseen_specs)
  file(STRINGS ${spec} is_mech REGEX "^mechanical:")
  if(is_mech)
    get_filename_component(stem ${spec} NAME_WE)
    add_test(NAME kinetic.${stem}
             COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_kinetic.py --idapbc ${BIN} ${spec})
  endif()
endforeach()
add_test(NAME kinetic.checker_can_fail
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_kinetic.py --self-test --idapbc ${BIN})
add_test(NAME solve.checker_can_fail
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_solution.py --self-test --idapbc ${BIN})

# One mutant per check of each checker, each rejected by the check it was planted for; the
# shipped specs derived once each, on two worker processes.
add_test(NAME golden.checker_can_fail
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/test_check_pdes.py)
set_tests_properties(golden.checker_can_fail PROPERTIES PROCESSORS 2)
add_test(NAME golden.paper_errata
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/crosscheck_paper.py)

# Every JSON result (pdes, solve, simulate) against specs/result.schema.json.
add_test(NAME schema COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/schema/validate.py --idapbc ${BIN}
                             --schema ${SRC}/specs/result.schema.json ${shipped_specs} ${pde_specs} ${unseen_specs})

# The batch regression over every shipped spec (expect blocks checked).
add_test(NAME batch.specs COMMAND ${BIN} batch ${SRC}/specs --jobs 2 --junit ${CMAKE_BINARY_DIR}/batch_specs.xml)
add_test(NAME batch.trust COMMAND ${BIN} batch ${SRC}/tests/golden/trust --jobs 2)

add_test(NAME cli COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/cli/test_cli.py --idapbc ${BIN}
                          --specs ${SRC}/specs --trust ${SRC}/tests/golden/trust)
if(EXISTS ${SRC}/tests/errors/run_errors.py)
  add_test(NAME errors COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/errors/run_errors.py --idapbc ${BIN}
                               --dir ${SRC}/tests/errors)
endif()

# Property test: 200 random solvable PDEs of a fixed seed, solved and checked independently
# (tests/property/README.md); the cases it found stay in tests/property/regressions.
add_test(NAME property COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/property/run_property.py
                               --idapbc ${BIN} --count 200 --seed 1 --jobs 2 --quiet)
set_tests_properties(property PROPERTIES PROCESSORS 2 TIMEOUT 900)
add_test(NAME property.checker_can_fail
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/property/run_property.py --self-test)
file(GLOB property_regressions ${SRC}/tests/property/regressions/*.yaml)
foreach(spec IN LISTS property_regressions)
  get_filename_component(stem ${spec} NAME_WE)
  add_test(NAME solve.property.${stem}
           COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/check_solution.py --idapbc ${BIN} ${spec})
endforeach()
# A crash that happened in about 1 run in 4: the same spec solved 12 times.
add_test(NAME repeat.collect_common_factors_recursion
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/repeat.py --idapbc ${BIN}
                 ${SRC}/tests/property/regressions/collect_common_factors_recursion.yaml)

# Inputs found by the fuzz targets (fuzz/, scripts/fuzz), replayed through
# the normal binary: exit 0, 1 or 2 within 5 s, never a crash or a hang.
add_test(NAME fuzz_regressions COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/fuzz/replay.py --idapbc ${BIN}
                                       --dir ${SRC}/tests/fuzz)

# Issue 12: the same spec and options give the same output on every run. Every spec under
# specs/ and tests/ (not tests/errors, tests/fuzz) solved 3 times, each in its own process;
# outputs without "timing" keys and exit codes compared. determinism.self_test shows that a
# fake binary whose output changes between runs is reported.
add_test(NAME determinism
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/determinism.py --idapbc ${BIN} --jobs 2
                 --quiet)
set_tests_properties(determinism PROPERTIES PROCESSORS 2 TIMEOUT 900)
add_test(NAME determinism.self_test
         COMMAND ${IDAPBC_PYTHON} ${SRC}/tests/golden/determinism.py --self-test)
