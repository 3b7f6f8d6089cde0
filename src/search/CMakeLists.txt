# The untrusted search: Groebner bases over Q with cofactors, on FLINT arithmetic. It proposes
# certificates; only derivcheck::core decides whether they prove anything.
add_library(derivcheck_search groebner.cpp sum_of_squares.cpp)
add_library(derivcheck::search ALIAS derivcheck_search)
target_link_libraries(derivcheck_search PUBLIC derivcheck::core derivcheck_flint)
derivcheck_target_settings(derivcheck_search)
