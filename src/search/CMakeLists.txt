# The untrusted search: Groebner bases over Q with cofactors, and factorisations of conditions,
# on FLINT arithmetic. It proposes; only derivcheck::core decides whether that proves anything.
add_library(derivcheck_search polynomial.cpp groebner.cpp factor.cpp sum_of_squares.cpp)
add_library(derivcheck::search ALIAS derivcheck_search)
target_link_libraries(derivcheck_search PUBLIC derivcheck::core derivcheck_flint)
derivcheck_target_settings(derivcheck_search)
