add_executable(engine_evaluation_tests assay_test.cc behaviour_class_test.cc body_shape_test.cc
  evaluator_batch_test.cc evaluator_skips_test.cc perturbation_test.cc viability_test.cc)
target_link_libraries(engine_evaluation_tests PRIVATE animat_first_party animat_view
  GTest::gtest_main)
target_compile_definitions(engine_evaluation_tests
  PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
animat_tests(engine_evaluation_tests SANITIZE)
