# plugins/: the plugin ABI (animat_plugin.h), the loader, the one table of first-party parts,
# and an example built against the header alone.

# The config across the plugin boundary, both sides.
add_library(animat_plugin_config STATIC plugin_config.cc)
target_link_libraries(animat_plugin_config PUBLIC animat_evaluation)

# The loader: parts from plugin libraries.
add_library(animat_plugins STATIC plugin_registry.cc)
target_link_libraries(animat_plugins PUBLIC animat_plugin_config PRIVATE ${CMAKE_DL_LIBS})

# The first-party table, one share per plugin library.
add_library(animat_parts_native STATIC parts_native.cc)
target_link_libraries(animat_parts_native PUBLIC animat_plugin_config PRIVATE animat_physics_native)
add_library(animat_parts_box2d STATIC parts_box2d.cc)
target_link_libraries(animat_parts_box2d PUBLIC animat_plugin_config PRIVATE animat_physics_box2d)
add_library(animat_parts_controllers STATIC parts_controllers.cc)
target_link_libraries(animat_parts_controllers PUBLIC animat_plugin_config)
add_library(animat_parts_tasks STATIC parts_tasks.cc)
target_link_libraries(animat_parts_tasks PUBLIC animat_plugin_config)

# The whole table in-process (tests, benchmarks): the same makers the plugin libraries call.
add_library(animat_first_party STATIC first_party.cc)
target_link_libraries(animat_first_party PUBLIC animat_parts_native animat_parts_box2d
  animat_parts_controllers animat_parts_tasks)

# First-party plugin libraries land next to build/animat, the first plugin directory searched.
function(animat_plugin target parts)
  add_library(${target} MODULE plugin_module.cc)
  set_target_properties(${target} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_compile_definitions(${target} PRIVATE ANIMAT_PLUGIN_PARTS=${parts})
  target_link_libraries(${target} PRIVATE animat_parts_${ARGN})
  install(TARGETS ${target} LIBRARY DESTINATION lib/animat)
endfunction()

animat_plugin(animat_backend_native native_parts native)
animat_plugin(animat_backend_box2d box2d_parts box2d)
animat_plugin(animat_controllers controller_parts controllers)
animat_plugin(animat_tasks task_parts tasks)
add_custom_target(animat_first_party_plugins
  DEPENDS animat_backend_native animat_backend_box2d animat_controllers animat_tasks)

install(FILES animat_plugin.h DESTINATION include/animat)

# The example sees nothing of the project but a copy of the installed header.
configure_file(animat_plugin.h ${CMAKE_CURRENT_BINARY_DIR}/sdk/animat_plugin.h COPYONLY)
add_library(example_task MODULE examples/example_task.c)
target_include_directories(example_task PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/sdk)
target_compile_options(example_task PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
set_target_properties(example_task PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugin_examples)
