# The derivcheck executable: options and exit codes only.
add_executable(derivcheck main.cpp inputs.cpp report_request.cpp large_stack.cpp)
target_link_libraries(derivcheck PRIVATE derivcheck::report derivcheck::expand CLI11::CLI11)
derivcheck_target_settings(derivcheck)
# The name an installed package defines (derivcheckConfig.cmake), so that derivcheck_add_tests()
# is the same code whether derivcheck is found or vendored with add_subdirectory.
add_executable(derivcheck::derivcheck ALIAS derivcheck)
# One version for the binary, the report and the CMake package: project(VERSION) in the top level.
target_compile_definitions(derivcheck PRIVATE DERIVCHECK_VERSION="${PROJECT_VERSION}")
