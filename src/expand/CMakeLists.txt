# derivcheck expand: generates derivations (untrusted) and has the checker judge them.
add_library(derivcheck_expand print.cpp expand.cpp blocks.cpp)
add_library(derivcheck::expand ALIAS derivcheck_expand)
target_link_libraries(derivcheck_expand PUBLIC derivcheck::report)
derivcheck_target_settings(derivcheck_expand)
