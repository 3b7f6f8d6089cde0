# End-to-end tests of `derivcheck latex`: the CLI against the golden files, and a real pdflatex
# on every golden .tex (pdflatex is a required test dependency: scripts/install-deps.sh).
add_test(NAME golden_latex_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:derivcheck>
                 ${PROJECT_SOURCE_DIR}/tests/golden/latex)
add_test(NAME latex_pdflatex
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile.sh ${PROJECT_SOURCE_DIR}/tests/golden/latex
                 $<TARGET_FILE:derivcheck>)
set_tests_properties(latex_pdflatex PROPERTIES TIMEOUT 120)

# The bundled derivations, typeset to one PDF (the corpus lives in derivations/).
if(EXISTS ${PROJECT_SOURCE_DIR}/derivations)
  add_test(NAME latex_bundled_pdf
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bundled_pdf.sh $<TARGET_FILE:derivcheck>
                   ${PROJECT_SOURCE_DIR}/derivations)
  set_tests_properties(latex_bundled_pdf PROPERTIES TIMEOUT 300)
endif()
# pdflatex runs: over 5 s each (13 s and 26 s measured with -j2), label slow
set_property(TEST latex_pdflatex APPEND PROPERTY LABELS slow)
if(TEST latex_bundled_pdf)
  set_property(TEST latex_bundled_pdf APPEND PROPERTY LABELS slow)
endif()
