# plugins/: the plugin ABI (animat_plugin.h), the registry that loads plugin libraries, the
# first-party plugins, and an example built against the header alone.
add_library(animat_plugins STATIC plugin_registry.cc)
target_link_libraries(animat_plugins PUBLIC animat_engine PRIVATE ${CMAKE_DL_LIBS})

add_library(animat_builtin STATIC builtin_components.cc)
target_link_libraries(animat_builtin PUBLIC animat_engine PRIVATE animat_physics_native animat_physics_box2d)

# First-party plugins land next to build/animat, the first plugin directory searched.
function(animat_plugin target)
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(${target} PRIVATE animat_plugins)
  install(TARGETS ${target} LIBRARY DESTINATION lib/animat)
endfunction()

animat_plugin(animat_backend_native backend_native.cc)
target_link_libraries(animat_backend_native PRIVATE animat_physics_native)
animat_plugin(animat_backend_box2d backend_box2d.cc)
target_link_libraries(animat_backend_box2d PRIVATE animat_physics_box2d)
animat_plugin(animat_controllers controllers.cc)
animat_plugin(animat_tasks tasks.cc)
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
