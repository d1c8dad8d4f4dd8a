# plugins/: the plugin ABI (animat_plugin.h), the registry of the parts built in and the loader
# of plugin libraries, and an example built against the header alone.

# The config across the plugin boundary, both sides.
add_library(animat_plugin_config STATIC plugin_config.cc)
target_link_libraries(animat_plugin_config PUBLIC animat_evaluation)

# The first-party parts, built in: one share per source folder.
add_library(animat_first_party STATIC first_party.cc parts_native.cc parts_box2d.cc
  parts_controllers.cc parts_tasks.cc plugin_registry.cc plugin_loader.cc plugin_adapters.cc)
target_link_libraries(animat_first_party PUBLIC animat_plugin_config
  PRIVATE animat_physics_native animat_physics_box2d ${CMAKE_DL_LIBS})
# The registry: the parts built in and those of plugin libraries.
add_library(animat_plugins INTERFACE)
target_link_libraries(animat_plugins INTERFACE animat_first_party)

install(FILES animat_plugin.h DESTINATION include/animat)

# The example sees nothing of the project but a copy of the installed header.
configure_file(animat_plugin.h ${CMAKE_CURRENT_BINARY_DIR}/sdk/animat_plugin.h COPYONLY)
add_library(example_task MODULE examples/example_task.c)
target_include_directories(example_task PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/sdk)
target_compile_options(example_task PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
set_target_properties(example_task PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugin_examples)
