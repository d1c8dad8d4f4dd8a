add_executable(engine_studies_tests crossval_test.cc stability_study_test.cc
  robustness_test.cc turning_analysis_test.cc)
target_link_libraries(engine_studies_tests PRIVATE animat_first_party animat_studies
  GTest::gtest_main)
target_compile_definitions(engine_studies_tests PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
animat_tests(engine_studies_tests SANITIZE)
