# base/: project-wide helpers below every other folder: input errors, the YAML reader, atomic
# files, seeded random numbers, statistics, run-time dispatch, provenance.
add_library(animat_base STATIC atomic_file.cc lane_dispatch.cc number_check.cc progress.cc
  provenance.cc statistics.cc
  yaml_reader.cc ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc)
target_link_libraries(animat_base PUBLIC animat_flags fmt::fmt yaml-cpp)

# The commit is read at every build (cmake/build_info.cmake rewrites build_info.cc only when it
# changes); the version and the build's target are fixed when CMake configures.
add_custom_target(animat_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cc -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc
  COMMENT "Reading the source tree's commit")
add_dependencies(animat_base animat_build_info)
set(build_target "${CMAKE_SYSTEM_PROCESSOR} ${CMAKE_BUILD_TYPE}")
string(STRIP "${CMAKE_CXX_FLAGS}" flags)
if(flags STREQUAL "")
  string(APPEND build_target ", default flags")
else()
  string(APPEND build_target ", flags ${flags}")
endif()
if(ANIMAT_NATIVE_ARCH)
  string(APPEND build_target ", -march=native")
endif()
if(ANIMAT_DISPATCH)
  string(APPEND build_target ", lane loops dispatched at run time")
else()
  string(APPEND build_target ", lane loops at the build's target")
endif()
set_source_files_properties(provenance.cc PROPERTIES COMPILE_DEFINITIONS
  "ANIMAT_VERSION=\"${PROJECT_VERSION}\";ANIMAT_BUILD_TARGET=\"${build_target}\"")
