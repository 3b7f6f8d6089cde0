# One target per layer; each links only the layers below it, so a wrong include fails to link.
#   core -> numeric -> diag -> syntax -> sema -> search/check -> report -> expand, tex -> cli
add_subdirectory(core)
add_subdirectory(numeric)
add_subdirectory(search)
add_subdirectory(diag)
add_subdirectory(syntax)
add_subdirectory(sema)
add_subdirectory(check)
add_subdirectory(report)
add_subdirectory(expand)
add_subdirectory(tex)
add_subdirectory(cli)
