# One target per layer; each links only the layers below it, so a wrong include fails to link.
add_subdirectory(core)
add_subdirectory(numeric)
add_subdirectory(search)
