# The include rule of the source tree (engine/README.md): no include runs up a level.
add_test(NAME layering.NoIncludeRunsUpALevel
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
