# The derivcheck executable: options and exit codes only.
add_executable(derivcheck main.cpp inputs.cpp)
target_link_libraries(derivcheck PRIVATE derivcheck::report derivcheck::expand CLI11::CLI11)
derivcheck_target_settings(derivcheck)
