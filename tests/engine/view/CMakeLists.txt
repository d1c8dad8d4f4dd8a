add_executable(engine_view_tests body_svg_test.cc fitness_plot_test.cc replay_test.cc
  svg_chart_test.cc)
target_link_libraries(engine_view_tests PRIVATE animat_first_party animat_evolution animat_view
  GTest::gtest_main)
target_compile_definitions(engine_view_tests PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
animat_tests(engine_view_tests SANITIZE)
