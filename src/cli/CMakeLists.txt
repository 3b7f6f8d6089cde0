# The derivcheck executable: options and exit codes only.
add_executable(derivcheck main.cpp inputs.cpp report_request.cpp)
target_link_libraries(derivcheck PRIVATE derivcheck::report CLI11::CLI11)
derivcheck_target_settings(derivcheck)
