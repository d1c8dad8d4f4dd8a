# The test plugins land in folders of ${animat_test_plugins}, which the tests name.
function(animat_test_plugin target source folder)
  add_library(${target} MODULE ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${animat_test_plugins}/${folder})
endfunction()

# A library whose constructor leaves a marker file: proof of whether a plugin folder was loaded.
animat_test_plugin(constructor_marker constructor_marker.c marker_plugin)

# Deliberately broken plugins for the loader's tests, and one built for the older ABI.
set(bad_plugins bad_abi no_entry duplicate_native abi4_controller holey_backend holey_task
  odd_task spaced_name)
foreach(bad IN LISTS bad_plugins)
  animat_test_plugin(${bad} ${bad}.c bad_plugins)
endforeach()

# Plugins whose callbacks return their failure values on request (ANIMAT_TEST_FAIL), and C++
# plugins whose registration throws, for the CLI's tests of each failure.
animat_test_plugin(failing_parts failing_parts.c failing_plugins)
target_link_libraries(failing_parts PRIVATE m)
# A plugin whose descriptor lives on its registration function's stack.
animat_test_plugin(stack_descriptor stack_descriptor.c stack_plugins)
foreach(throwing throwing_entry throwing_raw_entry)
  animat_test_plugin(${throwing} ${throwing}.cc throwing_plugins)
  target_link_libraries(${throwing} PRIVATE animat_plugin_config)
endforeach()

# The first-party parts exported through the C ABI under other names (a real plugin library).
add_library(abi_first_party MODULE abi_first_party.cc)
target_link_libraries(abi_first_party PRIVATE animat_first_party)
set_target_properties(abi_first_party PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${animat_test_plugins}/abi_plugins)

add_executable(plugins_tests plugin_registry_test.cc plugin_config_test.cc
  first_party_identity_test.cc part_keys_test.cc)
target_link_libraries(plugins_tests PRIVATE animat_plugins animat_first_party animat_studies
  GTest::gtest_main)
target_compile_definitions(plugins_tests PRIVATE
  ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANIMAT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  ANIMAT_BAD_PLUGIN_DIR="${animat_test_plugins}/bad_plugins"
  ANIMAT_ABI_PLUGIN_DIR="${animat_test_plugins}/abi_plugins"
  ANIMAT_FAILING_PLUGIN_DIR="${animat_test_plugins}/failing_plugins")
add_dependencies(plugins_tests abi_first_party failing_parts example_task ${bad_plugins})
animat_tests(plugins_tests SANITIZE)
