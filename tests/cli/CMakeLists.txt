# End to end: the derivcheck binary's --report writes JSON and JUnit that parse and validate.
add_executable(report_probe report_probe.cpp)
target_link_libraries(report_probe PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
target_include_directories(report_probe PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
derivcheck_target_settings(report_probe)

add_test(NAME "cli: --report writes JSON and JUnit reports"
         COMMAND ${CMAKE_COMMAND} -DDERIVCHECK=$<TARGET_FILE:derivcheck> -DPROBE=$<TARGET_FILE:report_probe>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/report_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/report_cli_test.cmake)

# The real JSON Schema validator and a strict XML parser, where this machine has them (Debian's
# python3 has no jsonschema, so CI may not; the C++ checks above always run).
find_program(DERIVCHECK_PYTHON3 NAMES python3)
if(DERIVCHECK_PYTHON3)
  execute_process(COMMAND ${DERIVCHECK_PYTHON3} -c "import jsonschema" RESULT_VARIABLE no_jsonschema
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(DERIVCHECK_PYTHON3 AND no_jsonschema EQUAL 0)
  add_test(NAME "cli: reports validate with python jsonschema and expat"
           COMMAND ${DERIVCHECK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_python_check.py $<TARGET_FILE:derivcheck>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_python)
else()
  message(STATUS "python3 with jsonschema not found: the reports are validated by the C++ checks only")
endif()

add_test(NAME "cli: the same seed gives the same report in every run"
         COMMAND ${CMAKE_COMMAND} -DDERIVCHECK=$<TARGET_FILE:derivcheck> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/reproducible
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_test.cmake)

# Inputs that cannot be read are reported (E501, with the reason), never skipped or read
# without bound; outputs that are not regular files are written into, never renamed over.
add_test(NAME "cli: unreadable inputs are reported with E501 and the reason"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inputs_cli_test.sh $<TARGET_FILE:derivcheck>
                 $<TARGET_FILE:report_probe> ${PROJECT_SOURCE_DIR}/docs/report.schema.json)
add_test(NAME "cli: - is standard output; FIFOs and devices are written into"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs_cli_test.sh $<TARGET_FILE:derivcheck>
                 $<TARGET_FILE:report_probe> ${PROJECT_SOURCE_DIR}/docs/report.schema.json ${PROJECT_SOURCE_DIR})
add_test(NAME "cli: deep input is checked up to the limits and refused past them, never a crash"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deep_input_test.sh $<TARGET_FILE:derivcheck>)

add_test(NAME "cli: a step past its time or memory budget is a limit, and the others are still checked"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/budget_test.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: a step past its time or memory budget is a limit, and the others are still checked"
                     PROPERTIES LABELS unit)

# Locations an editor can jump to: --format gcc read by the committed GitHub problem matcher
# (.github/derivcheck-problem-matcher.json), the console's file:line:col, JUnit's step lines.
find_program(DERIVCHECK_PYTHON3_FOR_LOCATIONS NAMES python3 REQUIRED)
add_test(NAME "cli: verdicts and problems carry file:line:col; the problem matcher reads --format gcc"
         COMMAND ${DERIVCHECK_PYTHON3_FOR_LOCATIONS} ${CMAKE_CURRENT_SOURCE_DIR}/locations_test.py
                 $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: verdicts and problems carry file:line:col; the problem matcher reads --format gcc"
                     PROPERTIES LABELS unit)

# The README's quick start on a fresh clone with a fresh build directory: it builds only the
# binary, prints progress, and the first verdicts appear (label slow: a configure, a build from
# the shared ccache and a link).
add_test(NAME "quickstart: a fresh clone's scripts/derivcheck check derivations/ builds, talks and checks"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quickstart_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("quickstart: a fresh clone's scripts/derivcheck check derivations/ builds, talks and checks"
                     PROPERTIES LABELS slow TIMEOUT 1800)

# A .tex or .md given to check (E503), E501's reasons, expand without the file's warnings.
add_test(NAME "cli: a .tex or .md file is one E503 error; expand keeps the file's warnings for --verbose"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/first_contact_test.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: a .tex or .md file is one E503 error; expand keeps the file's warnings for --verbose"
                     PROPERTIES LABELS unit)

# Over 5 s each (measured with -j2 on the shared 2-core machine, where they took 11-73 s): label
# slow, so that `ctest -LE slow` / `scripts/test -LE slow` leaves them out while developing.
set_property(TEST "cli: the same seed gives the same report in every run"
                  "cli: a step past its time or memory budget is a limit, and the others are still checked"
                  "cli: - is standard output; FIFOs and devices are written into"
                  "cli: unreadable inputs are reported with E501 and the reason"
                  "cli: a .tex or .md file is one E503 error; expand keeps the file's warnings for --verbose"
             APPEND PROPERTY LABELS slow)

# The build's progress in a log: a line at least every ~10 s, with a fake ninja (25 s).
add_test(NAME "quickstart: scripts/build.sh in a log is never silent for more than 12 s"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_progress_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("quickstart: scripts/build.sh in a log is never silent for more than 12 s"
                     PROPERTIES LABELS slow TIMEOUT 120)
