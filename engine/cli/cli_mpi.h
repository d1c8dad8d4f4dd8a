// One evolution run across processes (Open MPI, under mpirun or srun): rank 0 runs the GA,
// owns the run directory, checkpoints and log, and deals the GA's tasks to every rank, itself
// included, a few at a time as each asks for more; the other ranks evaluate what they are dealt
// with their OpenMP threads. Tasks and their seeds are the same as in one process, so the run
// is the same to the bit for any number of processes and threads. Without mpirun (or in a
// build without MPI) there is one process and nothing changes.
//
// A stop (SIGINT or SIGTERM, to any rank) is coordinated by rank 0: a rank that has the signal
// answers the tasks it is dealt with the signal instead of results, rank 0 then deals no more,
// gives the batch up (BatchAbandoned) once every rank has answered, and the run ends with a
// checkpoint of the last finished generation; every rank exits with rank 0's code.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "engine/evolution/evolution.h"

namespace animat::mpi {

// Starts MPI where the process was launched by mpirun or srun; ends it when destroyed.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

int rank();  // 0 without MPI
int size();  // 1 without MPI
// Ends every process with the exit code (rank 0, on an error the others cannot know of).
[[noreturn]] void abort(int code);

// Thrown on a rank above 0 when rank 0 ended the run with a nonzero exit code: the rank exits
// with it, saying nothing (rank 0 says what was saved).
struct Ended {
  int code;
};

// Rank 0: sends the experiment to the other ranks, which wait for it in serve().
void share_experiment(const Experiment& e);
// Ranks above 0: the experiment from rank 0, then the tasks dealt until rank 0 ends the run
// (throws Ended when it ends with a nonzero code). `stop`: the signal this rank was sent (0:
// none), set by its handler.
void serve(const std::function<const Components&(const Experiment&)>& components_for,
           const std::atomic<int>& stop);
// Rank 0: the dealer of the other ranks (after share_experiment); `stop` is rank 0's signal, and
// takes the signal of another rank when that stops the run. Then the end of the run, with the
// code every other rank exits with.
std::unique_ptr<TaskDealer> make_dealer(std::atomic<int>& stop);
void end_run(int code);

}  // namespace animat::mpi
