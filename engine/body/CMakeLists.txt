# The step pipeline (development -> adult), controllers, diffusion, body shapes and files.
add_library(animat_body STATIC body_damage.cc body_file.cc body_shapes.cc body_simulation.cc body_topology.cc
  controller_waveform.cc)
target_link_libraries(animat_body PUBLIC animat_model)
