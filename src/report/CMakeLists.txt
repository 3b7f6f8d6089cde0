# Renderings of the result tree (console, JSON, JUnit), and writing them to files atomically.
add_library(derivcheck_report console.cpp summary.cpp json_report.cpp junit_report.cpp atomic_file.cpp)
add_library(derivcheck::report ALIAS derivcheck_report)
target_link_libraries(derivcheck_report PUBLIC derivcheck::check
                                        PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
derivcheck_target_settings(derivcheck_report)
