# The GA, run directories and checkpoints.
add_library(animat_evolution STATIC evolution.cc evolution_checkpoint.cc evolution_run.cc
  evolution_wire.cc hall_of_fame.cc run_directory.cc run_jsonl.cc)
target_link_libraries(animat_evolution PUBLIC animat_evaluation spdlog::spdlog)
