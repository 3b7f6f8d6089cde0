# derivcheck_add_tests(): one CTest test per .deriv file, for a course repository's CI.
#
#   derivcheck_add_tests(DIRECTORY <dir> [EXPECT pass|fail] [REPORT junit] [LABELS <label>...])
#
# DIRECTORY  searched recursively for *.deriv, and for *.tex files with a `% derivcheck:` line
#            (LaTeX slides checked in place by `derivcheck tex`, docs/tex.md; other .tex files,
#            preambles and the like, are left alone). Relative paths: to the calling
#            CMakeLists.txt. New files are picked up by the next build (the glob is CONFIGURE_DEPENDS).
# EXPECT     pass (default): the test passes when derivcheck exits 0, i.e. every block meets
#            its own expectation. A block that documents a wrong slide says `expect refuted`
#            itself, so a file of proofs and known slide errors is still EXPECT pass.
#            fail: the file as a whole is expected NOT to meet its expectations (a known-broken
#            file not yet fixed): the test passes only when derivcheck exits 1. Bad input (65),
#            an internal error (70) or a usage error (2) fail the test in both modes: they are
#            never an expected failure.
# REPORT     junit: also write a JUnit XML file per test, one testcase per block, to
#            <build>/derivcheck-junit/<test name with / as .>.xml, for CI to collect.
# LABELS     CTest labels added to every test (each also has the label `derivcheck`).
#
# Each test is named <dir relative to the top-level source dir>/<file without .deriv>, e.g.
# derivations/rotation, and runs `derivcheck check --quiet <file>` in the top-level source dir,
# so paths in the output and in the JUnit file are relative to the repository. A .tex file's
# test keeps its extension (slides/rotation.tex) and runs `derivcheck tex --quiet <file>`.
#
# The same file serves an installed derivcheck (find_package defines the imported target
# derivcheck::derivcheck) and a vendored one (add_subdirectory defines derivcheck::derivcheck
# as an alias of the real target): the function only names derivcheck::derivcheck.
include_guard(GLOBAL)

function(derivcheck_add_tests)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "DIRECTORY;EXPECT" "REPORT;LABELS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "derivcheck_add_tests: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_DIRECTORY)
    message(FATAL_ERROR "derivcheck_add_tests: DIRECTORY <dir> is required")
  endif()
  if(NOT TARGET derivcheck::derivcheck)
    message(FATAL_ERROR "derivcheck_add_tests: no target derivcheck::derivcheck; call "
                        "find_package(derivcheck) or add_subdirectory(<derivcheck>) first")
  endif()
  if(NOT DEFINED ARG_EXPECT)
    set(ARG_EXPECT pass)
  endif()
  if(NOT ARG_EXPECT MATCHES "^(pass|fail)$")
    message(FATAL_ERROR "derivcheck_add_tests: EXPECT must be pass or fail, not '${ARG_EXPECT}' "
                        "(a block that should be refuted says `expect refuted` in the .deriv file)")
  endif()
  set(junit OFF)
  foreach(kind IN LISTS ARG_REPORT)
    if(kind STREQUAL "junit")
      set(junit ON)
    else()
      message(FATAL_ERROR "derivcheck_add_tests: REPORT supports junit, not '${kind}'")
    endif()
  endforeach()

  get_filename_component(dir "${ARG_DIRECTORY}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${dir}")
    message(FATAL_ERROR "derivcheck_add_tests: DIRECTORY ${dir} does not exist")
  endif()
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${dir}/*.deriv")
  file(GLOB_RECURSE tex_files CONFIGURE_DEPENDS "${dir}/*.tex")
  foreach(tex IN LISTS tex_files)
    file(STRINGS "${tex}" header REGEX "^[ \t]*%[ \t]*derivcheck:" LIMIT_COUNT 1)
    if(header)
      list(APPEND files "${tex}")
    endif()
  endforeach()
  list(SORT files)
  if(NOT files)
    message(WARNING "derivcheck_add_tests: no .deriv files (or .tex files with a % derivcheck: header) in ${dir}")
  endif()

  # Test names are unique by construction when they start with the directory's path in the
  # repository; a directory outside the source tree is named by its last component.
  file(RELATIVE_PATH dir_name "${CMAKE_SOURCE_DIR}" "${dir}")
  if(dir_name STREQUAL "" OR dir_name MATCHES "^\\.\\./")
    get_filename_component(dir_name "${dir}" NAME)
  endif()
  set(junit_dir "${CMAKE_BINARY_DIR}/derivcheck-junit")
  if(junit)
    # derivcheck writes the report but does not create its directory.
    file(MAKE_DIRECTORY "${junit_dir}")
  endif()

  foreach(file IN LISTS files)
    file(RELATIVE_PATH rel "${dir}" "${file}")
    set(command check)
    if(rel MATCHES "\\.tex$")
      set(command tex)
    endif()
    string(REGEX REPLACE "\\.deriv$" "" rel "${rel}")
    set(name "${dir_name}/${rel}")
    file(RELATIVE_PATH input "${CMAKE_SOURCE_DIR}" "${file}")
    if(input MATCHES "^\\.\\./")
      set(input "${file}")
    endif()

    set(args ${command} --quiet "${input}")
    if(junit)
      string(REPLACE "/" "." report_name "${name}")
      set(report "${junit_dir}/${report_name}.xml")
      # Two tests writing one report would silently overwrite each other (a/b.deriv, a.b.deriv).
      get_property(taken GLOBAL PROPERTY DERIVCHECK_JUNIT_FILES)
      if(report IN_LIST taken)
        message(FATAL_ERROR "derivcheck_add_tests: two tests would write ${report}; rename ${file}")
      endif()
      set_property(GLOBAL APPEND PROPERTY DERIVCHECK_JUNIT_FILES "${report}")
      list(APPEND args --report "junit=${report}")
    endif()

    if(ARG_EXPECT STREQUAL "pass")
      # Direct, so that `ctest -V` shows the exact command to rerun by hand.
      add_test(NAME "${name}" COMMAND "$<TARGET_FILE:derivcheck::derivcheck>" ${args}
               WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
    else()
      # Not WILL_FAIL: that would also accept exit 65 and 70. The script accepts exit 1 only.
      add_test(NAME "${name}"
               COMMAND "${CMAKE_COMMAND}" "-DDERIVCHECK_COMMAND=$<TARGET_FILE:derivcheck::derivcheck>;${args}"
                       -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/DerivcheckExpectFail.cmake"
               WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
    endif()
    set(labels derivcheck ${ARG_LABELS})
    set_tests_properties("${name}" PROPERTIES LABELS "${labels}")
  endforeach()
endfunction()
