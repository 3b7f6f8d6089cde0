derivcheck_unit_test(test_core
  SOURCES core/algebra_test.cpp core/theorem_test.cpp
  LIBS derivcheck::core)
derivcheck_unit_test(test_numeric
  SOURCES numeric/twin_test.cpp
  LIBS derivcheck::numeric)
add_subdirectory(search)
