# Sabotaged builds, made only here: each is the derivcheck binary with one check removed by a
# compile definition, and each CTest below passes only if the test material catches it. A
# suite that still passed with a check removed would not be testing that check.
#
# The sabotaged source file is compiled into the executable itself; the linker then takes its
# symbols from there and never pulls the library's own object for that file.

function(derivcheck_sabotaged name definition source)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/src/cli/main.cpp ${PROJECT_SOURCE_DIR}/${source})
  target_compile_definitions(${name} PRIVATE ${definition} DERIVCHECK_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${name} PRIVATE derivcheck::cli derivcheck::report derivcheck::expand_command derivcheck::tex CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
  derivcheck_target_settings(${name})
endfunction()

derivcheck_sabotaged(derivcheck_no_vacuity DERIVCHECK_SABOTAGE_NO_VACUITY src/check/settle.cpp)
derivcheck_sabotaged(derivcheck_ignore_assumptions DERIVCHECK_SABOTAGE_IGNORE_ASSUMPTIONS src/check/step_checker.cpp)

find_program(DERIVCHECK_SABOTAGE_PYTHON3 NAMES python3)
if(DERIVCHECK_SABOTAGE_PYTHON3)
  # without the vacuity check, t*p/t = p under t^2 = 0 is "proved": the soundness case must fail
  add_test(NAME "sabotage: the vacuity check removed fails the soundness suite"
           COMMAND ${DERIVCHECK_SABOTAGE_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/soundness/run_case.py
                   $<TARGET_FILE:derivcheck_no_vacuity> ${PROJECT_SOURCE_DIR}/tests/soundness/vacuous_square_zero.deriv
                   ${CMAKE_CURRENT_BINARY_DIR}/no_vacuity)
  set_tests_properties("sabotage: the vacuity check removed fails the soundness suite" PROPERTIES WILL_FAIL TRUE LABELS unit)
  # and the same binary still passes a case without conditions: the sabotage is what fails
  add_test(NAME "sabotage: the vacuity-less build still proves what needs no vacuity check"
           COMMAND ${DERIVCHECK_SABOTAGE_PYTHON3} ${PROJECT_SOURCE_DIR}/tests/soundness/run_case.py
                   $<TARGET_FILE:derivcheck_no_vacuity> ${PROJECT_SOURCE_DIR}/tests/soundness/must_prove/cos_of_abs.deriv
                   ${CMAKE_CURRENT_BINARY_DIR}/no_vacuity_control)
  set_tests_properties("sabotage: the vacuity-less build still proves what needs no vacuity check" PROPERTIES LABELS unit)
endif()

# assumptions ignored: the corpus's steps that need |q| = 1 are no longer proved
add_test(NAME "sabotage: assumptions ignored fail the bundled corpus"
         COMMAND $<TARGET_FILE:derivcheck_ignore_assumptions> check -q --color=never ${PROJECT_SOURCE_DIR}/derivations)
set_tests_properties("sabotage: assumptions ignored fail the bundled corpus" PROPERTIES WILL_FAIL TRUE LABELS unit)
# the whole corpus with the sabotaged binary: over 5 s (13 s measured with -j2), label slow
set_property(TEST "sabotage: assumptions ignored fail the bundled corpus" APPEND PROPERTY LABELS slow)
