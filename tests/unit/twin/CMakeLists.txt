# The twin's guard, and two sabotaged builds of it. Each sabotaged executable compiles
# sources of the twin again with a sabotage definition and links them ahead of the static
# libraries, so their objects replace the library's (an archive member is never pulled: every
# symbol it defines is already defined). Only these executables carry the definitions.
derivcheck_unit_test(test_twin_guard
  SOURCES twin_guard_test.cpp
  LIBS derivcheck::check)
target_include_directories(test_twin_guard PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)  # support/

function(derivcheck_twin_sabotage name definition)
  set(sources "")
  foreach(source IN LISTS ARGN)
    list(APPEND sources ${PROJECT_SOURCE_DIR}/src/${source})
  endforeach()
  add_executable(${name} twin_guard_test.cpp ${sources})
  target_compile_definitions(${name} PRIVATE ${definition})
  target_link_libraries(${name} PRIVATE derivcheck::check Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests/unit)
  derivcheck_target_settings(${name})
  # passes iff the sabotaged build's guard test fails on its assertion (not by crashing)
  add_test(NAME "sabotage: ${definition} is caught by the twin guard"
           COMMAND ${CMAKE_COMMAND} -DTEST=$<TARGET_FILE:${name}> -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_caught.cmake)
  set_tests_properties("sabotage: ${definition} is caught by the twin guard" PROPERTIES
                       ENVIRONMENT "DERIVCHECK_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS sabotage)
endfunction()

# the cross product flipped in both evaluators of the twin: the tape the cross-check runs, and
# the tree walk it falls back to
derivcheck_twin_sabotage(test_twin_guard_sabotage_twin DERIVCHECK_SABOTAGE_TWIN numeric/evaluate.cpp numeric/tape.cpp)
derivcheck_twin_sabotage(test_twin_guard_sabotage_no_bound DERIVCHECK_SABOTAGE_NO_TWIN_BOUND check/cross_check.cpp)
# each sabotaged guard runs the corpus: over 5 s (16-20 s measured with -j2), label slow
set_property(TEST "sabotage: DERIVCHECK_SABOTAGE_TWIN is caught by the twin guard"
                  "sabotage: DERIVCHECK_SABOTAGE_NO_TWIN_BOUND is caught by the twin guard"
             APPEND PROPERTY LABELS slow)
