# engine/: the backend interface, body topology, the step pipeline, controllers, and the CLI.
add_library(animat_engine STATIC
  assay.cc
  behaviour_class.cc
  body_file.cc
  config_schema.cc
  experiment.cc
  body_shapes.cc
  body_simulation.cc
  body_topology.cc
  controller_waveform.cc
  diffusion_lanes.cc
  components.cc
  crossval.cc
  evaluation_locomotion.cc
  experiment_scene.cc
  evaluation_food.cc
  evaluator.cc
  evolution.cc
  evolution_checkpoint.cc
  evolution_run.cc
  fitness_plot.cc
  precision_study.cc
  body_svg.cc
  replay.cc
  replay_html.cc
  replay_recorder.cc
  run_directory.cc
  svg_chart.cc
  turning_analysis.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_viewer.cc
  stability_study.cc
  statistics.cc
  force_laws.cc
  instability_guard.cc
)
target_link_libraries(animat_engine
  PUBLIC animat_genome animat_topology OpenMP::OpenMP_CXX PRIVATE spdlog::spdlog)

# The default experiment, embedded in the binary; editing the YAML re-runs this step.
set(quick_yaml ${PROJECT_SOURCE_DIR}/experiments/quick.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${quick_yaml})
file(READ ${quick_yaml} ANIMAT_QUICK_YAML)
configure_file(embedded_experiments.cc.in embedded_experiments.cc @ONLY)
# The replay viewer page, embedded the same way.
set(viewer_html ${CMAKE_CURRENT_SOURCE_DIR}/replay_viewer.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${viewer_html})
file(READ ${viewer_html} ANIMAT_REPLAY_VIEWER_HTML)
configure_file(embedded_viewer.cc.in embedded_viewer.cc @ONLY)

add_executable(animat cli_main.cc cli_analyze.cc cli_assay.cc cli_bench.cc cli_champion.cc cli_config.cc
  cli_crossval.cc cli_evolve.cc cli_genome.cc cli_plot.cc cli_plugins.cc cli_replay.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_experiments.cc)
target_link_libraries(animat PRIVATE animat_plugins CLI11::CLI11 fmt::fmt)
# The first-party plugins are loaded from beside the executable: build them with it.
add_dependencies(animat animat_first_party_plugins)
install(TARGETS animat RUNTIME DESTINATION bin)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Body topology: Gabriel graph, outline and chambers. Compiled without floating-point
# contraction: whether a*b + c*d becomes an FMA is the compiler's choice per expression, and
# the fast Gabriel graph must round its predicate exactly as the brute-force reference does.
# -Wno-psabi: without AVX-512 GCC notes that passing 8-double vectors by value has another ABI;
# they only pass between internal functions of one file.
add_library(animat_topology STATIC topology_gabriel.cc topology_faces.cc)
target_link_libraries(animat_topology PUBLIC animat_flags Eigen3::Eigen)
target_compile_options(animat_topology PRIVATE -ffp-contract=off -Wno-psabi)
