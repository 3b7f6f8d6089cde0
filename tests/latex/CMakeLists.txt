# End-to-end tests of `derivcheck latex`: the CLI against the golden files, and a real pdflatex
# on every golden .tex (pdflatex is a required test dependency: scripts/install-deps.sh).
add_test(NAME golden_latex_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:derivcheck>
                 ${PROJECT_SOURCE_DIR}/tests/golden/latex)
add_test(NAME latex_pdflatex
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile.sh ${PROJECT_SOURCE_DIR}/tests/golden/latex
                 $<TARGET_FILE:derivcheck>)
set_tests_properties(latex_pdflatex PROPERTIES TIMEOUT 120)
add_test(NAME golden_latex_layout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_golden.sh $<TARGET_FILE:derivcheck>
                 ${PROJECT_SOURCE_DIR}/tests/golden/latex/layout)
set_tests_properties(golden_latex_layout PROPERTIES TIMEOUT 120 LABELS "golden;latex")

# The bundled derivations, typeset to one PDF (the corpus lives in derivations/).
if(EXISTS ${PROJECT_SOURCE_DIR}/derivations)
  add_test(NAME latex_bundled_pdf
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bundled_pdf.sh $<TARGET_FILE:derivcheck>
                   ${PROJECT_SOURCE_DIR}/derivations)
  set_tests_properties(latex_bundled_pdf PROPERTIES TIMEOUT 300)
  add_test(NAME latex_beamer_fragments
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/beamer_fragments.sh $<TARGET_FILE:derivcheck>
                   ${PROJECT_SOURCE_DIR}/derivations)
  set_tests_properties(latex_beamer_fragments PROPERTIES TIMEOUT 300 LABELS "latex;slow")
  # every line of the corpus fits the page, as an article and as Beamer frames
  foreach(kind article beamer)
    add_test(NAME latex_fits_page_${kind}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fits_page.sh $<TARGET_FILE:derivcheck>
                     ${PROJECT_SOURCE_DIR}/derivations ${kind})
    set_tests_properties(latex_fits_page_${kind} PROPERTIES TIMEOUT 300 LABELS "latex;slow")
  endforeach()
endif()

# Raw TeX: injections refused, every allowlisted command and random accepted strings compiled
# with pdflatex, no file contents in the PDF (raw_tex_test.sh).
add_executable(tex_examples tex_examples.cpp)
target_link_libraries(tex_examples PRIVATE derivcheck::sema)
derivcheck_target_settings(tex_examples)
add_test(NAME latex_raw_tex
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/raw_tex_test.sh $<TARGET_FILE:derivcheck> $<TARGET_FILE:tex_examples>)
set_tests_properties(latex_raw_tex PROPERTIES TIMEOUT 400)
# pdflatex runs: over 5 s each (13 s and 26 s measured with -j2), label slow
set_property(TEST latex_pdflatex APPEND PROPERTY LABELS slow)
if(TEST latex_bundled_pdf)
  set_property(TEST latex_bundled_pdf APPEND PROPERTY LABELS slow)
endif()
