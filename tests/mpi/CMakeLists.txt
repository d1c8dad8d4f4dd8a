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
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_run.cmake)
  add_test(NAME mpi.ExperimentNamedWithoutAFolderRuns
           COMMAND ${CMAKE_COMMAND} -DANIMAT=$<TARGET_FILE:animat> -DMPIRUN=${MPIEXEC_EXECUTABLE}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_relative
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_relative_file.cmake)
  foreach(t IN LISTS mpi_stop_tests)
    string(REPLACE ":" ";" t ${t})
    list(GET t 0 name)
    list(GET t 1 sig)
    list(GET t 2 target)
    add_test(NAME mpi.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_stop.sh $<TARGET_FILE:animat>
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
