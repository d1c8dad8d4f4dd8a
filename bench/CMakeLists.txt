# build/animat_bench: Google Benchmark scenes, built by default, never run by ctest.
add_executable(animat_bench bench_box2d.cc bench_evaluation.cc bench_grn.cc bench_native.cc
  bench_topology.cc)
target_link_libraries(animat_bench PRIVATE animat_first_party animat_evolution animat_physics_box2d
  animat_physics_native
  benchmark::benchmark_main)
target_compile_definitions(animat_bench PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(animat_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
