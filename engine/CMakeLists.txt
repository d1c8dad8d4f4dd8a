# engine/: the backend interface, body topology, the step pipeline, controllers, and the CLI.
add_library(animat_engine STATIC
  body_file.cc
  body_shapes.cc
  body_simulation.cc
  body_topology.cc
  controller_waveform.cc
  force_laws.cc
  instability_guard.cc
)
target_link_libraries(animat_engine PUBLIC animat_genome animat_topology)

add_library(animat_topology STATIC topology_gabriel.cc topology_faces.cc)
target_link_libraries(animat_topology PUBLIC animat_flags Eigen3::Eigen)

add_executable(animat cli_main.cc cli_genome.cc)
target_link_libraries(animat PRIVATE animat_engine CLI11::CLI11 fmt::fmt)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
