# The house rules, checked (tests/structure/README.md): layers include only downward, functions
# stay short, the code is formatted as .clang-format says. Each reads only the source tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(layering ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py)
add_test(NAME "structure: every include is downward in the layering"
         COMMAND Python3::Interpreter ${layering} ${PROJECT_SOURCE_DIR})
# the test's own negative case: the upward include of the fixture must be reported
add_test(NAME "structure: the layering test reports an upward include"
         COMMAND Python3::Interpreter ${layering} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/upward_include)
set_tests_properties("structure: the layering test reports an upward include" PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/low/low.cpp:1: includes high/high.h \\(derivcheck_high\\), but derivcheck_low links only nothing")
add_test(NAME "structure: no function over 60 lines except flat switch tables"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/function_length_test.sh ${PROJECT_SOURCE_DIR} 60)
add_test(NAME "structure: every C++ file is formatted as .clang-format says"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${PROJECT_SOURCE_DIR})
# the test's own negative case: the fixture's unformatted file must be reported
add_test(NAME "structure: the format test reports an unformatted file"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/unformatted)
set_tests_properties("structure: the format test reports an unformatted file" PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/unformatted.cpp: error: not formatted")
set_tests_properties("structure: every include is downward in the layering"
                     "structure: the layering test reports an upward include"
                     "structure: no function over 60 lines except flat switch tables"
                     "structure: every C++ file is formatted as .clang-format says"
                     "structure: the format test reports an unformatted file"
                     PROPERTIES LABELS structure SKIP_RETURN_CODE 77)
add_test(NAME "structure: no Catch2 test name holds a semicolon"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_names_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("structure: no Catch2 test name holds a semicolon" PROPERTIES LABELS structure)
# the test's own negative case: the fixture's name with a semicolon must be reported
add_test(NAME "structure: the test-name test reports a semicolon"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_names_test.sh ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/semicolon_name)
set_tests_properties("structure: the test-name test reports a semicolon" PROPERTIES LABELS structure
                     PASS_REGULAR_EXPRESSION "name_test.cpp:4:TEST_CASE")
