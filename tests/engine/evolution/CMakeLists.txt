add_executable(engine_evolution_tests evolution_test.cc run_directory_test.cc)
target_link_libraries(engine_evolution_tests PRIVATE animat_first_party animat_evolution
  GTest::gtest_main)
target_compile_definitions(engine_evolution_tests
  PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
animat_tests(engine_evolution_tests SANITIZE)
