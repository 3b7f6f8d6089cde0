# Golden tests: the console output and diagnostics of derivcheck on fixed inputs, compared
# byte for byte. scripts/update-golden rewrites the expectations for review.
foreach(group errors check)
  file(GLOB cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${group} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*.deriv)
  foreach(case ${cases})
    string(REGEX REPLACE "\\.deriv$" "" name ${case})
    add_test(NAME golden/${group}/${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh $<TARGET_FILE:derivcheck>
                     ${CMAKE_CURRENT_SOURCE_DIR}/${group} ${name})
    set_tests_properties(golden/${group}/${name} PROPERTIES LABELS golden)
  endforeach()
endforeach()

# The hints for common mistakes: a table of mistakes and the hint each must get.
add_test(NAME golden/errors/hints
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_hints.sh $<TARGET_FILE:derivcheck>
                 ${CMAKE_CURRENT_SOURCE_DIR}/errors/hints.tsv)
set_tests_properties(golden/errors/hints PROPERTIES LABELS golden)
