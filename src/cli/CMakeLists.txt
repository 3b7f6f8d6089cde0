# The derivcheck executable: options and exit codes only. What can be tested without running
# the binary (inputs, report requests, exit codes) is a library that tests/unit/cli links.
add_library(derivcheck_cli inputs.cpp report_request.cpp exit_codes.cpp large_stack.cpp latex_output.cpp spot_command.cpp)
add_library(derivcheck::cli ALIAS derivcheck_cli)
find_package(Threads REQUIRED)
target_link_libraries(derivcheck_cli PUBLIC derivcheck::report
                                     PRIVATE Threads::Threads CLI11::CLI11 nlohmann_json::nlohmann_json)
derivcheck_target_settings(derivcheck_cli)

add_executable(derivcheck main.cpp)
target_link_libraries(derivcheck PRIVATE derivcheck::cli derivcheck::report derivcheck::expand_command derivcheck::tex CLI11::CLI11)
derivcheck_target_settings(derivcheck)
# The name an installed package defines (derivcheckConfig.cmake), so that derivcheck_add_tests()
# is the same code whether derivcheck is found or vendored with add_subdirectory.
add_executable(derivcheck::derivcheck ALIAS derivcheck)
# One version for the binary, the report and the CMake package: project(VERSION) in the top level.
target_compile_definitions(derivcheck PRIVATE DERIVCHECK_VERSION="${PROJECT_VERSION}")
