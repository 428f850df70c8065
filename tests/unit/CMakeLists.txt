add_executable(unit_tests placeholder.cpp)
target_link_libraries(unit_tests PRIVATE idapbc::pipeline GTest::gtest_main idapbc_warnings)
add_test(NAME unit COMMAND unit_tests)
