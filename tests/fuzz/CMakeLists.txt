# The libFuzzer harness (tests/fuzz/README.md). Only in a build configured with
# -DDERIVCHECK_FUZZ=ON and clang, which instruments every derivcheck target with
# -fsanitize=fuzzer-no-link,address,undefined (see the top-level CMakeLists.txt); scripts/fuzz
# does that configure in build-fuzz/.
add_executable(check_source_fuzzer check_source_fuzzer.cpp)
target_link_libraries(check_source_fuzzer PRIVATE derivcheck::check)
derivcheck_target_settings(check_source_fuzzer)
target_link_options(check_source_fuzzer PRIVATE -fsanitize=fuzzer)

# The same over derivcheck tex: LaTeX sources read, transcribed and mapped back.
add_executable(tex_source_fuzzer tex_source_fuzzer.cpp)
target_link_libraries(tex_source_fuzzer PRIVATE derivcheck::tex)
derivcheck_target_settings(tex_source_fuzzer)
target_link_options(tex_source_fuzzer PRIVATE -fsanitize=fuzzer)
