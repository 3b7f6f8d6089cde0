# Build speed. GiNaC's headers (ginac.h with CLN) cost ~2.7 s of CPU in every translation unit
# that includes them, which is nearly all of derivcheck's: they are precompiled once, in
# derivcheck_core, and every target that links the core reuses that one precompiled header
# (REUSE_FROM: the same compiler flags, derivcheck_target_settings). Targets below the core
# (diag, syntax) do not get it: force-including GiNaC would make them need libginac to link.
option(DERIVCHECK_PCH "Precompile the GiNaC headers once and reuse them in every target above the core" ON)

function(derivcheck_precompile target)
  if(NOT DERIVCHECK_PCH)
    return()
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(${target} PRIVATE -Xclang -fno-pch-timestamp)
  endif()
  if(target STREQUAL "derivcheck_core")
    target_precompile_headers(derivcheck_core PRIVATE <ginac/ginac.h> <algorithm> <map> <memory> <optional> <string>
                                                      <vector>)
  else()
    target_precompile_headers(${target} REUSE_FROM derivcheck_core)
  endif()
endfunction()

# ccache caches the compilations that use the header with CCACHE_SLOPPINESS (set where the
# launcher is, in the top-level CMakeLists.txt), and, for clang, without the header's timestamp.
