# derivcheck expand: writes derivations (untrusted); the checker judges them.
# The rewriting sits below check: check_source hands it `expand` blocks through sema's
# Expander interface (sema/expansion.h).
add_library(derivcheck_expand build.cpp polynomial.cpp vector_algebra.cpp matrix_form.cpp rules.cpp product_rule.cpp
                              expand.cpp block_expander.cpp)
add_library(derivcheck::expand ALIAS derivcheck_expand)
target_link_libraries(derivcheck_expand PUBLIC derivcheck::sema)
derivcheck_target_settings(derivcheck_expand)

# The `derivcheck expand` subcommand's driver: above check (it checks what it wrote) and
# report (it typesets it).
add_library(derivcheck_expand_command command.cpp)
add_library(derivcheck::expand_command ALIAS derivcheck_expand_command)
target_link_libraries(derivcheck_expand_command PUBLIC derivcheck::report)
derivcheck_target_settings(derivcheck_expand_command)
