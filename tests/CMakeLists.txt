# Test suite: unit tests per module, golden tests over every shipped spec,
# error-case tests pinning exact diagnostics, CLI tests on the built binary.
find_package(GTest REQUIRED)
add_subdirectory(unit)
