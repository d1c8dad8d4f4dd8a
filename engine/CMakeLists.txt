# engine/: the step pipeline, experiment config, GA, evaluator, checkpoints and the CLI.
add_executable(animat cli_main.cc cli_genome.cc)
target_link_libraries(animat PRIVATE animat_genome CLI11::CLI11 fmt::fmt)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
