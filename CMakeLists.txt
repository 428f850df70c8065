cmake_minimum_required(VERSION 3.25)
project(idapbc VERSION 0.1.0 LANGUAGES CXX)

# idapbc: symbolic solution of IDA-PBC matching equations.
# Each pipeline stage is one static library under lib/<stage>; a stage links
# only the stages before it (see STYLE.md in the brief).

option(IDAPBC_BUILD_TESTS "Build the test suite" ON)
option(IDAPBC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(IDAPBC_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments every library)" OFF)
option(IDAPBC_STATIC_CAS "Link GiNaC, CLN and GMP statically into non-PIE executables" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1")

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Odeint
# The stages need GiNaC's and CLN's headers; each executable chooses how it links them.
add_library(idapbc_cas INTERFACE)
target_include_directories(idapbc_cas INTERFACE ${GINAC_INCLUDE_DIRS} ${CLN_INCLUDE_DIRS})
target_compile_options(idapbc_cas INTERFACE
                       "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/lib/expr/include/idapbc/expr/ginac_prelude.hpp")
add_library(idapbc_cas_shared INTERFACE)
target_link_libraries(idapbc_cas_shared INTERFACE PkgConfig::GINAC PkgConfig::CLN)
# GiNaC orders terms by hash values seeded with the addresses of its type descriptors. In a
# shared library those move with every run (ASLR), and so did our output; linked statically
# into a non-PIE executable they are fixed at link time, so every run of the binary gives the
# same answer byte for byte (tests/golden/determinism.py). It also starts faster (no dynamic
# relocation of GiNaC's symbols). Debian ships the archives in libginac-dev and libcln-dev.
# Only the CLI links them so: the unit tests build GiNaC objects in static initializers, which
# must run after GiNaC's and CLN's own (guaranteed only when those are shared libraries).
find_library(IDAPBC_GINAC_A NAMES libginac.a)
find_library(IDAPBC_CLN_A NAMES libcln.a)
find_library(IDAPBC_GMP_A NAMES libgmp.a)
find_library(IDAPBC_YAML_A NAMES libyaml-cpp.a)
add_library(idapbc_cas_cli INTERFACE)
# Start-up and speed: the CLI is linked fully static (libc, libstdc++, libgcc and yaml-cpp too;
# fmt is used header-only everywhere, Debian ships no archive of it), so that nothing is loaded
# or relocated at start-up and calls into libstdc++ (dynamic_cast, operator new, which GiNaC
# makes all the time) need no PLT: idapbc --version 5.6 -> 4.4 ms with only libc and libm
# shared, 3.7 ms fully static. A static link normally takes crtbeginT.o, which registers the
# whole .eh_frame with the unwinder: the first exception thrown then sorts every FDE of the
# binary (+1.2 ms). We link crtbegin.o under that name instead (the -B directory below), which
# leaves the unwinder to find FDEs through PT_GNU_EH_FRAME (--eh-frame-hdr) and dl_iterate_phdr,
# as in a dynamic executable. Not under the sanitizers, whose runtime must replace libstdc++'s
# operator new. The libraries' code is placed first, at a fixed address (library_text.ld): a
# change of our own code then no longer moves theirs, which alone moved run times by up to 9 %.
set(IDAPBC_CLI_STATIC_RUNTIME OFF)
if(IDAPBC_STATIC_CAS AND NOT IDAPBC_FUZZ AND IDAPBC_GINAC_A AND IDAPBC_CLN_A AND IDAPBC_GMP_A)
  target_link_libraries(idapbc_cas_cli INTERFACE ${IDAPBC_GINAC_A} ${IDAPBC_CLN_A} ${IDAPBC_GMP_A}
                        ${CMAKE_DL_LIBS})
  # GiNaC seeds the hashes of its classes with the addresses of their type names (in .rodata).
  # All of GiNaC comes first, ahead of our own objects (link options come before them on the
  # command line), and .rodata starts at a fixed address instead of after .text: those
  # addresses then do not move when our code changes, so that printed forms (and the costs that
  # follow from them) are the same from build to build, not only from run to run. (Should .text
  # ever outgrow the 60 MB below that address, the link fails: the sections would overlap.)
  target_link_options(idapbc_cas_cli INTERFACE -no-pie "LINKER:--section-start=.rodata=0x4000000"
                      "LINKER:--whole-archive" ${IDAPBC_GINAC_A} "LINKER:--no-whole-archive")
  message(STATUS "idapbc: the CLI links GiNaC, CLN and GMP statically (non-PIE)")
  find_library(IDAPBC_LIBC_A NAMES libc.a)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=crtbegin.o
                  OUTPUT_VARIABLE IDAPBC_CRTBEGIN OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IDAPBC_SANITIZE AND IDAPBC_YAML_A AND IDAPBC_LIBC_A AND IS_ABSOLUTE "${IDAPBC_CRTBEGIN}"
     AND EXISTS "${IDAPBC_CRTBEGIN}")
    set(IDAPBC_CRT_DIR ${CMAKE_BINARY_DIR}/static-crt)
    file(MAKE_DIRECTORY ${IDAPBC_CRT_DIR})
    file(COPY_FILE ${IDAPBC_CRTBEGIN} ${IDAPBC_CRT_DIR}/crtbeginT.o ONLY_IF_DIFFERENT)
    target_link_options(idapbc_cas_cli INTERFACE -static -B${IDAPBC_CRT_DIR}/ "LINKER:--eh-frame-hdr"
                        "LINKER:-T,${CMAKE_CURRENT_SOURCE_DIR}/apps/idapbc/library_text.ld")
    set(IDAPBC_CLI_STATIC_RUNTIME ON)
    message(STATUS "idapbc: the CLI is linked fully static")
  endif()
else()
  target_link_libraries(idapbc_cas_cli INTERFACE idapbc_cas_shared)
endif()
if(TARGET yaml-cpp::yaml-cpp)
  set(IDAPBC_YAML yaml-cpp::yaml-cpp)
else()
  set(IDAPBC_YAML yaml-cpp)
endif()
if(IDAPBC_CLI_STATIC_RUNTIME)
  # The archive for a consumer with IDAPBC_STATIC_RUNTIME set (the CLI), else the shared library.
  set(IDAPBC_YAML "$<IF:$<BOOL:$<TARGET_PROPERTY:IDAPBC_STATIC_RUNTIME>>,${IDAPBC_YAML_A},${IDAPBC_YAML}>")
endif()

add_library(idapbc_warnings INTERFACE)
target_compile_options(idapbc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(IDAPBC_SANITIZE)
  target_compile_options(idapbc_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(idapbc_warnings INTERFACE -fsanitize=address,undefined
                      -fno-sanitize-recover=undefined)
endif()

# idapbc_stage(NAME SOURCES... DEPS ...): one pipeline stage library.
function(idapbc_stage name)
  cmake_parse_arguments(S "" "" "SOURCES;DEPS" ${ARGN})
  add_library(idapbc_${name} STATIC ${S_SOURCES})
  add_library(idapbc::${name} ALIAS idapbc_${name})
  target_include_directories(idapbc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib/${name}/include)
  target_link_libraries(idapbc_${name} PUBLIC ${S_DEPS} PRIVATE idapbc_warnings)
endfunction()

idapbc_stage(core SOURCES lib/core/src/error.cpp lib/core/src/cli_errors.cpp lib/core/src/suggest.cpp
             DEPS fmt::fmt-header-only)
idapbc_stage(expr SOURCES lib/expr/src/symbol_table.cpp lib/expr/src/parse.cpp
             lib/expr/src/algebra.cpp lib/expr/src/tex_name.cpp lib/expr/src/print.cpp
             lib/expr/src/trig.cpp lib/expr/src/cse.cpp lib/expr/src/compile.cpp
             lib/expr/src/gave_up.cpp lib/expr/src/linear.cpp lib/expr/src/factor.cpp
             DEPS idapbc::core idapbc_cas)
idapbc_stage(spec SOURCES lib/spec/src/source.cpp lib/spec/src/read_spec.cpp
             DEPS idapbc::expr ${IDAPBC_YAML} nlohmann_json::nlohmann_json)
idapbc_stage(model SOURCES lib/model/src/build_model.cpp lib/model/src/checks.cpp
             DEPS idapbc::spec)
idapbc_stage(matching SOURCES lib/matching/src/annihilator.cpp lib/matching/src/matching.cpp
             lib/matching/src/kinetic.cpp
             DEPS idapbc::model)
idapbc_stage(pfaffian SOURCES lib/pfaffian/src/pfaffian.cpp
             DEPS idapbc::matching)
idapbc_stage(integrals SOURCES lib/integrals/src/quadrature.cpp lib/integrals/src/ode.cpp
             lib/integrals/src/ansatz.cpp lib/integrals/src/first_integrals.cpp
             lib/integrals/src/multipliers.cpp lib/integrals/src/time_functions.cpp
             lib/integrals/src/darboux.cpp lib/integrals/src/linear.cpp
             DEPS idapbc::pfaffian)
idapbc_stage(solution SOURCES lib/solution/src/solution.cpp lib/solution/src/mechanical.cpp
             lib/solution/src/instantiate.cpp lib/solution/src/ke_system.cpp
             DEPS idapbc::integrals)
idapbc_stage(control SOURCES lib/control/src/control.cpp lib/control/src/equilibrium.cpp
             lib/control/src/definite.cpp lib/control/src/dense.cpp lib/control/src/landscape.cpp
             lib/control/src/tune.cpp lib/control/src/conditions.cpp lib/control/src/region.cpp
             DEPS idapbc::solution)
idapbc_stage(simulate SOURCES lib/simulate/src/simulate.cpp lib/simulate/src/figure.cpp
             DEPS idapbc::control Boost::headers)
idapbc_stage(emit SOURCES lib/emit/src/json.cpp lib/emit/src/latex.cpp lib/emit/src/text.cpp
             lib/emit/src/solution.cpp lib/emit/src/code.cpp lib/emit/src/names.cpp lib/emit/src/readable.cpp lib/emit/src/display.cpp lib/emit/src/paper.cpp
             DEPS idapbc::simulate nlohmann_json::nlohmann_json)
idapbc_stage(pipeline SOURCES lib/pipeline/src/pipeline.cpp
             DEPS idapbc::emit)

add_executable(idapbc apps/idapbc/main.cpp apps/idapbc/batch.cpp)
find_package(Threads REQUIRED)
target_link_libraries(idapbc PRIVATE idapbc::pipeline idapbc_cas_cli CLI11::CLI11 Threads::Threads idapbc_warnings)
target_compile_definitions(idapbc PRIVATE IDAPBC_VERSION="${PROJECT_VERSION}")
set_target_properties(idapbc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/apps/idapbc
                                        IDAPBC_STATIC_RUNTIME ${IDAPBC_CLI_STATIC_RUNTIME})
if(IDAPBC_CLI_STATIC_RUNTIME)
  set_property(TARGET idapbc APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/idapbc/library_text.ld)
endif()

if(IDAPBC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(IDAPBC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
