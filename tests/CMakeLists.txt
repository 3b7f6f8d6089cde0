find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One test binary per module keeps link times short on a 2-core machine.
function(derivcheck_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  derivcheck_target_settings(${name})
  # the core's precompiled GiNaC header, for the tests of the layers that link the core
  if(T_LIBS MATCHES "derivcheck::(core|numeric|search|sema|check|report|expand|tex|cli)")
    derivcheck_precompile(${name})
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
                       PROPERTIES ENVIRONMENT "DERIVCHECK_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS unit)
endfunction()

add_subdirectory(unit)
add_subdirectory(golden)
add_subdirectory(soundness)  # must-not-prove cases and their true counterparts

# The main job, as a course repository's CI runs it: every file of the bundled corpus meets its
# expectations, one test per file, through the same function the installed package provides.
derivcheck_add_tests(DIRECTORY ${PROJECT_SOURCE_DIR}/derivations REPORT junit LABELS corpus)
# The example slides, checked in place (derivcheck tex), the same way.
derivcheck_add_tests(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/slides REPORT junit LABELS corpus tex)

# The installed package and the add_subdirectory route, end to end with examples/course-repo.
add_subdirectory(package)

add_subdirectory(latex)
add_subdirectory(tex)
add_subdirectory(cli)  # end to end through the derivcheck binary
add_subdirectory(sabotage)  # builds with one check removed: the tests must catch each
add_subdirectory(structure)  # the house rules: layering, function length, formatting

# derivcheck expand end to end (exit codes, -o, --emit latex against the golden files).
add_test(NAME golden_expand_cli
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/expand/cli_test.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})

# A file with an expand block is checked once: one evaluation per reported step (DERIVCHECK_TRACE).
add_test(NAME expand_block_checked_once
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/expand/trace_test.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})

# Random well-typed claims of known truth through the binary (label slow; tests/property/README.md).
add_subdirectory(property)
# The same verdicts under seeds 1-20, for the corpus and the assumption-heavy tests/seeds/.
add_test(NAME seed_stable_verdicts
         COMMAND ${CMAKE_COMMAND} -DDERIVCHECK=$<TARGET_FILE:derivcheck> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/seed_stable -P ${PROJECT_SOURCE_DIR}/tests/seeds/seed_stability_test.cmake)
set_tests_properties(seed_stable_verdicts PROPERTIES LABELS slow)
# over 5 s (52 s measured with -j2 on the shared machine): label slow, like the ones below it
set_property(TEST golden_expand_cli APPEND PROPERTY LABELS slow)
