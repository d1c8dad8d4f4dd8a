# build/animat: the commands. The only wing that includes plugins/.
add_executable(animat cli_main.cc cli_numbers.cc cli_analyze.cc cli_assay.cc cli_bench.cc cli_champion.cc
  cli_config.cc cli_crossval.cc cli_evolve.cc cli_genome.cc cli_mpi.cc cli_plot.cc
  cli_plugins.cc cli_replay.cc cli_robustness.cc cli_suggest.cc cli_summary.cc)
target_link_libraries(animat PRIVATE animat_plugins animat_evolution animat_studies CLI11::CLI11
  spdlog::spdlog)
# Where `animat bench` finds its shipped scenes when run from another folder.
set_source_files_properties(cli_bench.cc PROPERTIES COMPILE_DEFINITIONS
  "ANIMAT_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# One run across processes under mpirun or srun, where Open MPI is installed.
if(MPI_C_FOUND)
  target_link_libraries(animat PRIVATE MPI::MPI_C)
  target_compile_definitions(animat PRIVATE ANIMAT_HAVE_MPI)
endif()
install(TARGETS animat RUNTIME DESTINATION bin)
set_target_properties(animat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
