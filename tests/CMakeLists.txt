# The tests, one folder per source folder, each with its own GoogleTest executable named after
# it (tests/engine/body: engine_body_tests), and the checks that run build/animat (tests/mpi,
# tests/viewer, tests/docs, tests/layering). Tests never depend on timing.
include(GoogleTest)

# The fast unit-test executables are labelled `sanitize` too: the set CI runs again in an
# ANIMAT_SANITIZE build (`cmake --build B --target sanitize_tests && ctest --test-dir B -L sanitize`).
add_custom_target(sanitize_tests)
function(animat_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SANITIZE" "" "")
  if(arg_SANITIZE)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitize)
    add_dependencies(sanitize_tests ${target})
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Where the test plugins (tests/plugins) land, each kind in its folder, which the tests name.
set(animat_test_plugins ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(base)
add_subdirectory(genome)
add_subdirectory(engine/topology)
add_subdirectory(engine/model)
add_subdirectory(engine/body)
add_subdirectory(engine/config)
add_subdirectory(engine/evaluation)
add_subdirectory(engine/evolution)
add_subdirectory(engine/studies)
add_subdirectory(engine/view)
add_subdirectory(physics_native)
add_subdirectory(physics_box2d)
add_subdirectory(plugins)
add_subdirectory(engine/cli)
add_subdirectory(golden)
add_subdirectory(layering)
add_subdirectory(viewer)
add_subdirectory(mpi)
add_subdirectory(docs)

# Every version of the dispatched loops this machine runs: the same hashes, the same Gabriel
# graphs as the brute force, the same bits at every batch width.
foreach(target v3 build)
  foreach(suite golden:golden_tests topology:engine_topology_tests
                physics_native:physics_native_tests)
    string(REPLACE ":" ";" suite ${suite})
    list(GET suite 0 name)
    list(GET suite 1 executable)
    add_test(NAME ${name}.lane_target_${target} COMMAND ${executable})
    set_tests_properties(${name}.lane_target_${target} PROPERTIES
      ENVIRONMENT ANIMAT_LANE_TARGET=${target})
  endforeach()
endforeach()
