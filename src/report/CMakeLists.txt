# Renderings of the result tree.
add_library(derivcheck_report console.cpp summary.cpp)
add_library(derivcheck::report ALIAS derivcheck_report)
target_link_libraries(derivcheck_report PUBLIC derivcheck::check)
derivcheck_target_settings(derivcheck_report)
