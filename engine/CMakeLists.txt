# engine/: everything between the genome and the user, in wings. Each wing includes only the
# wings listed before it (and base/, genome/); see engine/README.md.
add_subdirectory(topology)
add_subdirectory(model)
add_subdirectory(body)
add_subdirectory(config)
add_subdirectory(evaluation)
add_subdirectory(evolution)
add_subdirectory(view)
add_subdirectory(studies)
# cli/ is added from the top level, after plugins/, the only folder above it.
