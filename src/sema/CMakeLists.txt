# Type checking and elaboration of the AST into typed core terms.
add_library(derivcheck_sema type_name.cpp program.cpp builtins.cpp tex_allowlist.cpp raw_tex.cpp elaborate.cpp)
add_library(derivcheck::sema ALIAS derivcheck_sema)
target_link_libraries(derivcheck_sema PUBLIC derivcheck::syntax derivcheck::core)
derivcheck_target_settings(derivcheck_sema)
