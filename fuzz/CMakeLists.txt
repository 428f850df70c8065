# libFuzzer targets (IDAPBC_FUZZ=ON; clang only). Every library target is
# instrumented for coverage and built with ASan and UBSan, through the
# idapbc_warnings interface they all link; the fuzz executables add
# libFuzzer's main. Run them with scripts/fuzz; they are not tests.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IDAPBC_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

set(IDAPBC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                           -fno-omit-frame-pointer)
target_compile_options(idapbc_warnings INTERFACE -fsanitize=fuzzer-no-link ${IDAPBC_FUZZ_SANITIZERS})
target_link_options(idapbc_warnings INTERFACE ${IDAPBC_FUZZ_SANITIZERS})

# idapbc_fuzz_target(NAME DEPS...): fuzz/NAME.cpp -> fuzz_NAME.
function(idapbc_fuzz_target name)
  add_executable(fuzz_${name} ${name}.cpp sanitizer_options.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} idapbc_cas_shared idapbc_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

idapbc_fuzz_target(spec_reader idapbc::spec)
idapbc_fuzz_target(expr_parser idapbc::expr)
