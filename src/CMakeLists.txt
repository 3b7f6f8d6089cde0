# One target per layer; each links only the layers below it, so a wrong include fails to link.
#   core -> numeric -> diag -> syntax -> sema -> expand -> search/check -> report -> expand_command, tex -> cli
# (sema hands `expand` blocks to the expander through an interface of its own, sema/expansion.h,
# which expand implements and check passes in)
add_subdirectory(core)
add_subdirectory(numeric)
add_subdirectory(search)
add_subdirectory(diag)
add_subdirectory(syntax)
add_subdirectory(sema)
add_subdirectory(expand)  # derivcheck_expand, and derivcheck_expand_command above report
add_subdirectory(check)
add_subdirectory(report)
add_subdirectory(tex)
add_subdirectory(cli)
