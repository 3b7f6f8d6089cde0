cmake_minimum_required(VERSION 3.21)
project(derivcheck VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Proof-checker for the derivations on lecture slides")

# derivcheck's own tests are built only when it is the top-level project, so that a course
# repository can vendor it with add_subdirectory without paying for them.
if(PROJECT_IS_TOP_LEVEL)
  option(DERIVCHECK_BUILD_TESTS "Build derivcheck's own test suite" ON)
else()
  option(DERIVCHECK_BUILD_TESTS "Build derivcheck's own test suite" OFF)
endif()
option(DERIVCHECK_BUILD_BENCH "Build the benchmarks (bench/; scripts/bench turns this on)" OFF)
option(DERIVCHECK_WERROR "Treat compiler warnings as errors (the CI preset turns this on)" OFF)
option(DERIVCHECK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# The libFuzzer build (scripts/fuzz, tests/fuzz/README.md): clang only; every target is
# instrumented for coverage and built with ASan + UBSan, and the fuzzer target is added.
option(DERIVCHECK_FUZZ "Build the libFuzzer harness (clang; instruments every target)" OFF)
# A course repository that vendors derivcheck installs its own things, not derivcheck.
option(DERIVCHECK_INSTALL "Install the derivcheck binary and its CMake package" ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # CCACHE_NOHASHDIR: with -g, ccache would hash the build directory, so the package test's
  # second build of these sources (a course repository that vendors derivcheck, in a temporary
  # directory) could not reuse this build's objects; sources are named by absolute path, so
  # nothing else differs. The price: an object reused across build directories records the
  # other one as its compilation directory in the debug info (source paths are relative to the
  # source root anyway, by -ffile-prefix-map).
  # CCACHE_SLOPPINESS: what ccache's manual asks for to cache compilations that use a
  # precompiled header (cmake/DerivcheckBuildSpeed.cmake): its macros and its timestamps (a
  # fresh .gch, and headers newer than the compilation, in a fresh clone) are not compared.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

find_package(PkgConfig REQUIRED)
# Debian ships GiNaC and CLN with pkg-config files only (no CMake config).
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_path(FLINT_INCLUDE_DIR flint/fmpq_mpoly.h REQUIRED)
add_library(derivcheck_flint INTERFACE)
find_library(GMP_LIBRARY gmp REQUIRED)  # FLINT's inline functions call GMP; Debian's libflint does not pull it in
target_link_libraries(derivcheck_flint INTERFACE ${FLINT_LIBRARY} ${GMP_LIBRARY})
target_include_directories(derivcheck_flint SYSTEM INTERFACE ${FLINT_INCLUDE_DIR})

include(cmake/DerivcheckWarnings.cmake)
include(cmake/DerivcheckBuildSpeed.cmake)

if(DERIVCHECK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DERIVCHECK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # before add_subdirectory(src): every library the fuzzer links is instrumented
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
# every layer from the core up, and the binary, share one precompiled GiNaC header
foreach(target derivcheck_core derivcheck_numeric derivcheck_search derivcheck_sema derivcheck_check
               derivcheck_report derivcheck_expand derivcheck_expand_command derivcheck_cli derivcheck)
  derivcheck_precompile(${target})
endforeach()

# derivcheck_add_tests(), for our own corpus and for a course repository that vendors derivcheck
# with add_subdirectory (functions are global, so it is defined for the caller too).
include(cmake/DerivcheckTests.cmake)
if(DERIVCHECK_INSTALL)
  include(cmake/DerivcheckPackage.cmake)
endif()

if(DERIVCHECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DERIVCHECK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The benchmarks are built on Catch2 like the tests, and only on request (scripts/bench turns
# this on): nothing the quick start or the tests run needs them, and they took minutes of a
# fresh build.
if(DERIVCHECK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
