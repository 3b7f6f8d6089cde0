# derivcheck tex: reads the equations of LaTeX sources and has the checker judge them.
add_library(derivcheck_tex math_lexer.cpp math_reader.cpp vocabulary.cpp displays.cpp transcript.cpp check_tex.cpp
            annotate.cpp)
add_library(derivcheck::tex ALIAS derivcheck_tex)
target_link_libraries(derivcheck_tex PUBLIC derivcheck::check)
derivcheck_target_settings(derivcheck_tex)
