# The soundness suite: must-not-prove cases (and their true counterparts in must_prove/), one
# CTest test per .deriv file, each judged by run_case.py against the `# expect:` line on the
# file's first line. See README.md in this directory.
find_program(DERIVCHECK_SOUNDNESS_PYTHON3 NAMES python3)
if(NOT DERIVCHECK_SOUNDNESS_PYTHON3)
  message(STATUS "python3 not found: the soundness suite (tests/soundness) is not run")
  return()
endif()

file(GLOB_RECURSE cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.deriv)
list(SORT cases)
foreach(case IN LISTS cases)
  string(REGEX REPLACE "\\.deriv$" "" name ${case})
  add_test(NAME soundness/${name}
           COMMAND ${DERIVCHECK_SOUNDNESS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py
                   $<TARGET_FILE:derivcheck> ${CMAKE_CURRENT_SOURCE_DIR}/${case}
                   ${CMAKE_CURRENT_BINARY_DIR}/reports --timeout 60
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # run_case.py kills derivcheck after 60 s and reports a hang; CTest's own timeout is a backstop.
  set_tests_properties(soundness/${name} PROPERTIES LABELS "soundness;unit" TIMEOUT 90)
endforeach()

# The runner itself, against a fake derivcheck: a runner that passed everything would make the
# suite worthless.
add_test(NAME soundness/runner_selftest
         COMMAND ${DERIVCHECK_SOUNDNESS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/runner_selftest.py)
set_tests_properties(soundness/runner_selftest PROPERTIES LABELS "soundness;unit" TIMEOUT 120)

# Over 5 s each (11-13 s measured with -j2 on the shared machine): label slow as well.
set_property(TEST soundness/runner_selftest soundness/huge_exponent_truncation_2_64
                  soundness/huge_exponent_truncation_2_64_plus_one soundness/huge_exponent_truncation_signed_2_63
             APPEND PROPERTY LABELS slow)
