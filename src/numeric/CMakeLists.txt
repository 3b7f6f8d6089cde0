# The numeric twin: Eigen (double) interpretation of core terms, for cross-checking verdicts.
add_library(derivcheck_numeric num_value.cpp evaluate.cpp compare.cpp ball_ex.cpp bounded_evaluate.cpp
                              tape_compile.cpp tape.cpp spot_sampler.cpp spot.cpp)
add_library(derivcheck::numeric ALIAS derivcheck_numeric)
target_link_libraries(derivcheck_numeric PUBLIC derivcheck::core Eigen3::Eigen)
derivcheck_target_settings(derivcheck_numeric)
