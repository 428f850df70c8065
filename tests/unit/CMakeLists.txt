# Unit tests, one folder per module, one executable (several small TUs).
add_executable(unit_tests
  core/test_suggest.cpp core/test_error.cpp
  expr/test_parse.cpp expr/test_algebra.cpp expr/test_print.cpp expr/test_compile.cpp expr/test_linear.cpp expr/test_factor.cpp
  expr/test_gave_up.cpp
  spec/test_read_spec.cpp
  model/test_model.cpp
  matching/test_matching.cpp matching/test_kinetic.cpp
  pfaffian/test_pfaffian.cpp
  integrals/test_quadrature.cpp integrals/test_ode.cpp integrals/test_ansatz.cpp
  integrals/test_multipliers.cpp integrals/test_time_functions.cpp
  integrals/test_darboux.cpp integrals/test_linear.cpp expr/test_zero_rows.cpp
  solution/test_solution.cpp solution/test_ke_ode.cpp
  control/test_equilibrium.cpp control/test_definite.cpp control/test_design.cpp control/test_region.cpp
  emit/test_emit.cpp emit/test_code.cpp emit/test_names.cpp emit/test_readable.cpp)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/lib/control/src  # control's, emit's and solution's internal headers
                           ${PROJECT_SOURCE_DIR}/lib/emit/src
                           ${PROJECT_SOURCE_DIR}/lib/solution/src)
target_compile_definitions(unit_tests PRIVATE IDAPBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(unit_tests PRIVATE idapbc::pipeline idapbc_cas_shared GTest::gtest_main idapbc_warnings)
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
