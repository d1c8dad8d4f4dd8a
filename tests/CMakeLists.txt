# GoogleTest suites, one folder per source folder. Tests never depend on timing.
include(GoogleTest)

add_executable(genome_tests
  genome/genome_file_test.cc
  genome/genome_operators_test.cc
  genome/genome_units_test.cc
  genome/grn_affinity_test.cc
  genome/grn_batch_test.cc
  genome/grn_viability_test.cc
)
target_link_libraries(genome_tests PRIVATE animat_genome GTest::gtest_main)
gtest_discover_tests(genome_tests DISCOVERY_TIMEOUT 60)

# A library whose constructor leaves a marker file: proof of whether a plugin folder was loaded.
add_library(constructor_marker MODULE plugins/constructor_marker.c)
set_target_properties(constructor_marker PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/marker_plugin)

add_executable(cli_tests engine/cli/cli_test.cc engine/cli/cli_safety_test.cc
  engine/cli/cli_reliability_test.cc engine/cli/cli_outputs_test.cc engine/cli/cli_records_test.cc)
target_link_libraries(cli_tests PRIVATE animat_flags GTest::gtest_main)
target_compile_definitions(cli_tests
  PRIVATE ANIMAT_BINARY="$<TARGET_FILE:animat>" ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANIMAT_MARKER_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/marker_plugin")
add_dependencies(cli_tests animat constructor_marker example_task)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

add_executable(engine_tests
  base/atomic_file_test.cc
  engine/body/body_simulation_test.cc
  engine/body/diffusion_test.cc
  engine/evaluation/behaviour_class_test.cc
  engine/model/instability_guard_test.cc
  engine/view/body_svg_test.cc
  engine/view/fitness_plot_test.cc
  engine/view/svg_chart_test.cc
)
target_link_libraries(engine_tests PRIVATE animat_view animat_physics_native GTest::gtest_main)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)

add_executable(physics_native_tests
  physics_native/native_lane_forces_test.cc
  physics_native/native_solver_test.cc
  physics_native/native_convergence_test.cc
  physics_native/native_forces_test.cc
  physics_native/native_invariants_test.cc
)
target_link_libraries(physics_native_tests PRIVATE animat_body animat_physics_native GTest::gtest_main)
gtest_discover_tests(physics_native_tests DISCOVERY_TIMEOUT 60)

add_executable(topology_tests engine/topology/topology_gabriel_test.cc
  engine/topology/topology_faces_test.cc)
target_link_libraries(topology_tests PRIVATE animat_topology animat_genome GTest::gtest_main)
gtest_discover_tests(topology_tests DISCOVERY_TIMEOUT 60)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(allocation_tests engine/body/allocation_test.cc)
target_link_libraries(allocation_tests PRIVATE animat_config animat_physics_native GTest::gtest_main)
gtest_discover_tests(allocation_tests DISCOVERY_TIMEOUT 60)

add_executable(conformance_tests engine/model/conformance_test.cc)
target_link_libraries(conformance_tests PRIVATE animat_evaluation animat_physics_box2d
  animat_physics_native GTest::gtest_main)

add_executable(physics_box2d_tests physics_box2d/box2d_backend_test.cc)
target_link_libraries(physics_box2d_tests PRIVATE animat_body animat_physics_box2d
  animat_physics_native GTest::gtest_main)
gtest_discover_tests(physics_box2d_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(conformance_tests DISCOVERY_TIMEOUT 60)

add_executable(experiment_tests engine/config/experiment_test.cc engine/evaluation/assay_test.cc
  engine/evaluation/evaluator_batch_test.cc engine/evaluation/evaluator_skips_test.cc
  engine/evaluation/viability_test.cc engine/evaluation/body_shape_test.cc
  engine/evaluation/perturbation_test.cc
  engine/evolution/evolution_test.cc engine/evolution/run_directory_test.cc
  engine/studies/crossval_test.cc engine/studies/stability_study_test.cc
  engine/studies/turning_analysis_test.cc engine/view/replay_test.cc)
target_link_libraries(experiment_tests PRIVATE animat_first_party animat_evolution animat_studies
  GTest::gtest_main)
target_compile_definitions(experiment_tests PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 60)

# Deliberately broken plugins for the loader's tests, and one built for the older ABI.
foreach(bad bad_abi no_entry duplicate_native abi4_controller holey_backend holey_task odd_task spaced_name)
  add_library(${bad} MODULE plugins/${bad}.c)
  target_include_directories(${bad} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${bad} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bad_plugins)
endforeach()

# Plugins whose callbacks return their failure values on request (ANIMAT_TEST_FAIL), and C++
# plugins whose registration throws, for the CLI's tests of each failure.
add_library(failing_parts MODULE plugins/failing_parts.c)
target_include_directories(failing_parts PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(failing_parts PRIVATE m)
set_target_properties(failing_parts PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/failing_plugins)
# A plugin whose descriptor lives on its registration function's stack.
add_library(stack_descriptor MODULE plugins/stack_descriptor.c)
target_include_directories(stack_descriptor PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(stack_descriptor PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stack_plugins)
foreach(throwing throwing_entry throwing_raw_entry)
  add_library(${throwing} MODULE plugins/${throwing}.cc)
  target_link_libraries(${throwing} PRIVATE animat_plugin_config)
  set_target_properties(${throwing} PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/throwing_plugins)
endforeach()

add_executable(cli_failure_tests engine/cli/cli_plugin_failures_test.cc
  engine/cli/cli_parallel_errors_test.cc)
target_link_libraries(cli_failure_tests PRIVATE animat_flags GTest::gtest_main)
target_compile_definitions(cli_failure_tests
  PRIVATE ANIMAT_BINARY="$<TARGET_FILE:animat>" ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANIMAT_FAILING_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/failing_plugins"
  ANIMAT_THROWING_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/throwing_plugins"
  ANIMAT_STACK_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/stack_plugins")
add_dependencies(cli_failure_tests animat failing_parts
  throwing_entry throwing_raw_entry stack_descriptor)
gtest_discover_tests(cli_failure_tests DISCOVERY_TIMEOUT 60)

# The first-party parts exported through the C ABI under other names (a real plugin library).
add_library(abi_first_party MODULE plugins/abi_first_party.cc)
target_link_libraries(abi_first_party PRIVATE animat_first_party)
set_target_properties(abi_first_party PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/abi_plugins)

add_executable(plugin_tests plugins/plugin_registry_test.cc plugins/plugin_config_test.cc
  plugins/first_party_identity_test.cc plugins/part_keys_test.cc)
target_link_libraries(plugin_tests PRIVATE animat_plugins animat_first_party animat_studies
  GTest::gtest_main)
target_compile_definitions(plugin_tests PRIVATE
  ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANIMAT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  ANIMAT_BAD_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_plugins"
  ANIMAT_ABI_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/abi_plugins"
  ANIMAT_FAILING_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/failing_plugins")
add_dependencies(plugin_tests abi_first_party failing_parts example_task bad_abi no_entry
  duplicate_native abi4_controller holey_backend holey_task odd_task spaced_name)
gtest_discover_tests(plugin_tests DISCOVERY_TIMEOUT 60)

# The replay viewer in a real browser (headless Chromium); the screenshot is kept in
# build/test_artefacts/.
add_test(NAME viewer.ReplayRendersInHeadlessChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.sh $<TARGET_FILE:animat>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_artefacts)
set_tests_properties(viewer.ReplayRendersInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77
  TIMEOUT 600)

# The include rule of the source tree (engine/README.md): no include runs up a level.
add_test(NAME layering.NoIncludeRunsUpALevel
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)

# An evolution run across processes, through real mpirun processes (where Open MPI is installed):
# the same run for any ranks and threads, an experiment in the current folder, and a stop by
# SIGTERM or SIGINT sent to every rank (as SLURM sends it) or to mpirun.
set(mpi_stop_tests
    SigtermToEveryRankStopsTheRunWithACheckpoint:TERM:ranks
    SigintToEveryRankStopsTheRunWithACheckpoint:INT:ranks
    SigtermToMpirunStopsTheRunWithACheckpoint:TERM:mpirun
    SigintToMpirunStopsTheRunWithACheckpoint:INT:mpirun)
set(mpi_tests RunIsTheSameForAnyRanksAndThreads ExperimentNamedWithoutAFolderRuns)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi.RunIsTheSameForAnyRanksAndThreads
           COMMAND ${CMAKE_COMMAND} -DANIMAT=$<TARGET_FILE:animat> -DMPIRUN=${MPIEXEC_EXECUTABLE}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_runs
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi_run.cmake)
  add_test(NAME mpi.ExperimentNamedWithoutAFolderRuns
           COMMAND ${CMAKE_COMMAND} -DANIMAT=$<TARGET_FILE:animat> -DMPIRUN=${MPIEXEC_EXECUTABLE}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_relative
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi_relative_file.cmake)
  foreach(t IN LISTS mpi_stop_tests)
    string(REPLACE ":" ";" t ${t})
    list(GET t 0 name)
    list(GET t 1 sig)
    list(GET t 2 target)
    add_test(NAME mpi.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_mpi_stop.sh $<TARGET_FILE:animat>
                     ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_stop_${sig}_${target}
                     ${sig} ${target})
    set_tests_properties(mpi.${name} PROPERTIES TIMEOUT 900)
  endforeach()
else()
  foreach(t IN LISTS mpi_tests mpi_stop_tests)
    string(REGEX REPLACE ":.*" "" name ${t})
    add_test(NAME mpi.${name}
             COMMAND ${CMAKE_COMMAND} -E echo "skipped: no MPI (mpirun) on this machine")
    set_tests_properties(mpi.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: no MPI")
  endforeach()
endif()

# The same bits in every build (tests/golden/golden_hashes.txt).
add_executable(golden_tests golden/golden_test.cc)
target_link_libraries(golden_tests PRIVATE animat_first_party animat_evolution GTest::gtest_main)
target_compile_definitions(golden_tests PRIVATE ANIMAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 60)
# Every version of the dispatched loops this machine runs: the same hashes, the same Gabriel
# graphs as the brute force, the same bits at every batch width.
foreach(target v3 build)
  foreach(suite golden topology physics_native)
    add_test(NAME ${suite}.lane_target_${target} COMMAND ${suite}_tests)
    set_tests_properties(${suite}.lane_target_${target} PROPERTIES
      ENVIRONMENT ANIMAT_LANE_TARGET=${target})
  endforeach()
endforeach()

# The figures the documentation quotes that a command reproduces in under a minute, each checked
# against the pages (tests/docs/check_figures.py; docs/figures.md lists them and the longer ones).
find_program(animat_docs_python NAMES python3)
if(animat_docs_python)
  set(figures_script ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_figures.py)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${figures_script})
  execute_process(COMMAND ${animat_docs_python} ${figures_script} --animat animat --list
                  OUTPUT_VARIABLE figure_ids OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" figure_ids "${figure_ids}")
  foreach(id IN LISTS figure_ids)
    add_test(NAME docs.${id}
             COMMAND ${animat_docs_python} ${figures_script} --animat $<TARGET_FILE:animat>
                     --only ${id})
    set_tests_properties(docs.${id} PROPERTIES LABELS docs TIMEOUT 300)
  endforeach()
  add_test(NAME docs.an_edited_figure_fails
           COMMAND ${animat_docs_python} ${figures_script} --animat $<TARGET_FILE:animat>
                   --self-test)
  set_tests_properties(docs.an_edited_figure_fails PROPERTIES LABELS docs TIMEOUT 300)
endif()
