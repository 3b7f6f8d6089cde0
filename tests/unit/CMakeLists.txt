derivcheck_unit_test(test_core
  SOURCES core/algebra_test.cpp core/theorem_test.cpp
  LIBS derivcheck::core)
derivcheck_unit_test(test_numeric
  SOURCES numeric/twin_test.cpp
  LIBS derivcheck::numeric)
derivcheck_unit_test(test_report
  SOURCES report/json_report_test.cpp report/junit_report_test.cpp report/atomic_file_test.cpp
  LIBS derivcheck::report nlohmann_json::nlohmann_json pugixml::pugixml)
add_subdirectory(search)
