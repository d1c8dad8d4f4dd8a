# The conformance suite runs the same checks on every backend.
add_executable(engine_model_tests conformance_test.cc instability_guard_test.cc)
target_link_libraries(engine_model_tests PRIVATE animat_evaluation animat_physics_box2d
  animat_physics_native GTest::gtest_main)
animat_tests(engine_model_tests SANITIZE)
