# Lexer, AST and parser of the derivation language.
add_library(derivcheck_syntax lexer.cpp parser.cpp print.cpp)
add_library(derivcheck::syntax ALIAS derivcheck_syntax)
target_link_libraries(derivcheck_syntax PUBLIC derivcheck::diag)
derivcheck_target_settings(derivcheck_syntax)
