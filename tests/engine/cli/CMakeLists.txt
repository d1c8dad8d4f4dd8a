# The commands of the real build/animat binary, with the test plugins of tests/plugins/.
add_executable(engine_cli_tests cli_test.cc cli_safety_test.cc cli_reliability_test.cc
  cli_outputs_test.cc cli_records_test.cc cli_plugin_failures_test.cc cli_parallel_errors_test.cc)
target_link_libraries(engine_cli_tests PRIVATE animat_flags GTest::gtest_main)
target_compile_definitions(engine_cli_tests PRIVATE
  ANIMAT_BINARY="$<TARGET_FILE:animat>" ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANIMAT_MARKER_PLUGIN_DIR="${animat_test_plugins}/marker_plugin"
  ANIMAT_FAILING_PLUGIN_DIR="${animat_test_plugins}/failing_plugins"
  ANIMAT_THROWING_PLUGIN_DIR="${animat_test_plugins}/throwing_plugins"
  ANIMAT_STACK_PLUGIN_DIR="${animat_test_plugins}/stack_plugins")
add_dependencies(engine_cli_tests animat example_task
  constructor_marker failing_parts throwing_entry throwing_raw_entry stack_descriptor)
animat_tests(engine_cli_tests)
