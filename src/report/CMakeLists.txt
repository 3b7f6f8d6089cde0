# Renderings of the result tree, and writing them to files atomically.
add_library(derivcheck_report console.cpp summary.cpp atomic_file.cpp)
add_library(derivcheck::report ALIAS derivcheck_report)
target_link_libraries(derivcheck_report PUBLIC derivcheck::check)
derivcheck_target_settings(derivcheck_report)
