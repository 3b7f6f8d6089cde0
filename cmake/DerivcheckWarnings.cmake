# Per-target compile settings: warnings (errors only when DERIVCHECK_WERROR is on, as in the
# CI preset), sanitizers when asked for, and a prefix map so no build path leaks into output.
function(derivcheck_target_settings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
  if(DERIVCHECK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DERIVCHECK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
