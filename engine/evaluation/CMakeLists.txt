# Parts by name, scene start, tests 1-5, viability, fitness, the evaluator, the assay.
add_library(animat_evaluation STATIC assay.cc behaviour_class.cc body_shape.cc command_options.cc
  components.cc
  evaluation_food.cc evaluation_food_tests.cc evaluation_locomotion.cc evaluator.cc experiment_scene.cc fitness.cc in_process_grn.cc)
target_link_libraries(animat_evaluation PUBLIC animat_config OpenMP::OpenMP_CXX PRIVATE spdlog::spdlog)
