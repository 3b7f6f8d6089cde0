# Tests for src/search. Relative sources of derivcheck_unit_test resolve against this directory,
# one below tests/unit, so the tests/unit-style "search/..." paths would miss; name them
# absolutely. tests/unit goes on the include path for "support/generic.h", as elsewhere.
derivcheck_unit_test(test_search
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/groebner_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/polynomial_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/factor_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/sum_of_squares_test.cpp
  LIBS derivcheck::search)
target_include_directories(test_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
