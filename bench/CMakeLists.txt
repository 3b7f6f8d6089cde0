# Benchmarks (not tests: they are not registered with CTest). Run them with scripts/bench.
find_package(Catch2 2.13 REQUIRED)
add_executable(bench_derivcheck checker_bench.cpp)
target_compile_definitions(bench_derivcheck PRIVATE CATCH_CONFIG_ENABLE_BENCHMARKING CATCH_CONFIG_MAIN
                                                    DERIVCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_derivcheck PRIVATE derivcheck::check Catch2::Catch2)
derivcheck_target_settings(bench_derivcheck)
# The table of docs/performance.md: scripts/bench runs it (and the peers' scripts in bench/peers/).
add_executable(bench_table table_bench.cpp)
target_compile_definitions(bench_table PRIVATE DERIVCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_table PRIVATE derivcheck::check)
derivcheck_target_settings(bench_table)
