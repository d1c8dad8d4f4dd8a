// One evolution run across processes (Open MPI, under mpirun or srun): rank 0 runs the GA,
// owns the run directory, checkpoints and log, and deals the GA's tasks to every rank, itself
// included, a few at a time as each asks for more; the other ranks evaluate what they are dealt
// with their OpenMP threads. Tasks and their seeds are the same as in one process, so the run
// is the same to the bit for any number of processes and threads. Without mpirun (or in a
// build without MPI) there is one process and nothing changes.
#pragma once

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

// Rank 0: sends the experiment to the other ranks, which wait for it in serve().
void share_experiment(const Experiment& e);
// Ranks above 0: the experiment from rank 0, then the tasks dealt until rank 0 ends the run.
void serve(const std::function<const Components&(const Experiment&)>& components_for);
// Rank 0: the dealer of the other ranks (after share_experiment), and the end of the run.
std::unique_ptr<TaskDealer> make_dealer();
void end_run();

}  // namespace animat::mpi
