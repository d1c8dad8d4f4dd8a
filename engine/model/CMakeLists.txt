# The model as a backend sees it: interface, scene and state, parameters, force laws, guard.
add_library(animat_model STATIC force_laws.cc instability_guard.cc)
target_link_libraries(animat_model PUBLIC animat_topology animat_genome)
