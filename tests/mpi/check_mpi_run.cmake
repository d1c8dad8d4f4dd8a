# One evolution run under mpirun is the same to the bit as in one process: 1, 2 and 3 ranks of
# 1 and 2 threads, every non-timing column of generations.csv and champion.yaml; a run started
# under mpirun and resumed under another number of ranks ends as the uninterrupted one; and
# --runs dealt over the ranks gives the runs of one process.
# -DANIMAT=build/animat -DMPIRUN=mpirun -DWORK=scratch folder
set(short --set tests.food_steps=1000 --set fitness.t_max=1000)
set(args evolve --set ga.population=16 ${short})
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run_animat out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${log}")
  endif()
endfunction()

# The columns of generations.csv before `seconds` (generation ... evaluations).
function(columns dir out)
  file(STRINGS ${dir}/generations.csv rows)
  set(kept "")
  foreach(row IN LISTS rows)
    string(REGEX REPLACE ",[^,]*,[^,]*$" "" row "${row}")
    string(APPEND kept "${row}\n")
  endforeach()
  # The champion without the lines naming the session that wrote it (start time, threads, ranks).
  file(STRINGS ${dir}/champion.yaml champion)
  list(FILTER champion EXCLUDE REGEX "^  (started|threads|ranks): ")
  string(REPLACE ";" "\n" champion "${champion}")
  set(${out} "${kept}${champion}" PARENT_SCOPE)
endfunction()

set(mpirun ${MPIRUN} --oversubscribe --allow-run-as-root)
run_animat(x ${ANIMAT} ${args} --generations 4 --threads 1 --out ${WORK}/alone)
columns(${WORK}/alone reference)
foreach(ranks 1 2 3)
  foreach(threads 1 2)
    set(dir ${WORK}/ranks${ranks}_threads${threads})
    run_animat(x ${mpirun} -n ${ranks} ${ANIMAT} ${args} --generations 4 --threads ${threads}
               --out ${dir})
    columns(${dir} got)
    if(NOT got STREQUAL reference)
      message(FATAL_ERROR "${ranks} ranks of ${threads} threads: not the run of one process\n"
                          "${got}\nagainst\n${reference}")
    endif()
  endforeach()
endforeach()

# Started on 3 ranks, stopped after 2 generations, resumed on 2 ranks to 4.
run_animat(x ${mpirun} -n 3 ${ANIMAT} ${args} --generations 2 --threads 1 --out ${WORK}/resumed)
run_animat(x ${mpirun} -n 2 ${ANIMAT} evolve --resume ${WORK}/resumed --generations 4 --threads 1)
columns(${WORK}/resumed got)
if(NOT got STREQUAL reference)
  message(FATAL_ERROR "a run resumed under mpirun is not the uninterrupted run\n${got}")
endif()
# --runs 3 on 2 ranks: each run the one process's --runs 3 makes.
set(runs evolve --set ga.population=8 ${short} --generations 1 --threads 1 --runs 3)
run_animat(x ${ANIMAT} ${runs} --out ${WORK}/runs_alone)
run_animat(x ${mpirun} -n 2 ${ANIMAT} ${runs} --out ${WORK}/runs_mpi)
foreach(i 000 001 002)
  columns(${WORK}/runs_alone/run_${i} want)
  columns(${WORK}/runs_mpi/run_${i} got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "--runs under mpirun: run_${i} differs from the one process's")
  endif()
endforeach()
message(STATUS "1-3 ranks x 1-2 threads, a resumed run and --runs: the runs of one process")
