# Source files, spans and diagnostics as data, with their text rendering.
add_library(derivcheck_diag source.cpp codes.cpp diagnostic.cpp render.cpp hints.cpp)
add_library(derivcheck::diag ALIAS derivcheck_diag)
target_include_directories(derivcheck_diag PUBLIC ${PROJECT_SOURCE_DIR}/src)
derivcheck_target_settings(derivcheck_diag)
