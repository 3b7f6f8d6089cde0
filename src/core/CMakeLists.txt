# The trusted core: the algebra, terms and their exact evaluation, and the checks that make
# Theorems. It depends on GiNaC/CLN and FLINT only: no parsing, printing, search or Eigen.
add_library(derivcheck_core
  domain.cpp algebra.cpp term.cpp evaluate.cpp statement.cpp abstraction.cpp symbol_order.cpp fraction.cpp theorem.cpp positivity.cpp real_system.cpp
  nonzero_premise.cpp sum_of_squares.cpp inequality.cpp cases.cpp instance.cpp side_cache.cpp)
add_library(derivcheck::core ALIAS derivcheck_core)
target_include_directories(derivcheck_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(derivcheck_core PUBLIC PkgConfig::GINAC derivcheck_flint)
derivcheck_target_settings(derivcheck_core)
