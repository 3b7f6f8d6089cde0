# derivcheck tex: the CLI end to end, the example slides against derivations/, and the slides
# compiling (the unit tests of the reader are in tests/unit/tex).
add_test(NAME "tex: the example slides pass, unread displays are listed, locations are the .tex file's"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tex_cli_test.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
add_test(NAME "tex: the example slides give the verdicts of derivations/, block by block"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_derivations.py $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
set_tests_properties("tex: the example slides pass, unread displays are listed, locations are the .tex file's"
                     "tex: the example slides give the verdicts of derivations/, block by block"
                     PROPERTIES LABELS tex)
add_test(NAME "tex: the example slides and their annotated copies compile with pdflatex"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compile_slides.sh $<TARGET_FILE:derivcheck> ${PROJECT_SOURCE_DIR})
set_tests_properties("tex: the example slides and their annotated copies compile with pdflatex" PROPERTIES LABELS "tex;slow" TIMEOUT 600)
