# The untrusted search: Groebner bases over Q with cofactors, on FLINT arithmetic. It proposes
# certificates; only derivcheck::core decides whether they prove anything.
add_library(derivcheck_search polynomial.cpp groebner.cpp)
add_library(derivcheck::search ALIAS derivcheck_search)
# FLINT's inline functions call GMP directly, and Debian's libflint.so does not carry GMP along
# for its users, so the link needs it named.
find_library(DERIVCHECK_GMP_LIBRARY gmp REQUIRED)
target_link_libraries(derivcheck_search PUBLIC derivcheck::core derivcheck_flint ${DERIVCHECK_GMP_LIBRARY})
derivcheck_target_settings(derivcheck_search)
