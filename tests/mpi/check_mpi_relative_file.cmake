# An experiment named without a folder (`mpirun -n 2 animat evolve e.yaml`, the file in the
# current folder) runs under mpirun as in one process.
# -DANIMAT=build/animat -DMPIRUN=mpirun -DSOURCE_DIR=source tree -DWORK=scratch folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
configure_file(${SOURCE_DIR}/experiments/quick.yaml ${WORK}/e.yaml COPYONLY)
set(args evolve e.yaml --set ga.population=16 --set tests.food_steps=1000
    --set fitness.t_max=1000 --generations 2 --threads 1)

function(run_animat)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} (in ${WORK}): exit ${rc}\n${log}")
  endif()
endfunction()

run_animat(${ANIMAT} ${args} --out alone)
run_animat(${MPIRUN} --oversubscribe --allow-run-as-root -n 2 ${ANIMAT} ${args} --out ranks2)
foreach(file generations.csv champion.yaml)
  file(STRINGS ${WORK}/alone/${file} want)
  file(STRINGS ${WORK}/ranks2/${file} got)
  if(file STREQUAL generations.csv)  # without the timed columns: seconds, evaluations_per_second
    list(TRANSFORM want REPLACE ",[^,]*,[^,]*$" "")
    list(TRANSFORM got REPLACE ",[^,]*,[^,]*$" "")
  else()  # without the session that wrote it: start time, threads, ranks
    list(FILTER want EXCLUDE REGEX "^  (started|threads|ranks): ")
    list(FILTER got EXCLUDE REGEX "^  (started|threads|ranks): ")
  endif()
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "e.yaml under mpirun: ${file} is not that of one process")
  endif()
endforeach()
message(STATUS "e.yaml, named without a folder, under mpirun -n 2: the run of one process")
