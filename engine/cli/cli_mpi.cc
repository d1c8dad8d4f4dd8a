#include "engine/cli/cli_mpi.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <omp.h>

#include "engine/evolution/evolution_wire.h"

#ifdef ANIMAT_HAVE_MPI
// The C API only: the C++ bindings Open MPI would pull in are deprecated and need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace animat::mpi {

#ifdef ANIMAT_HAVE_MPI
namespace {

constexpr int kTask = 1;    // rank 0 -> a worker: {first task, count}; count 0 ends the batch
constexpr int kResult = 2;  // a worker -> rank 0: the first task's index, then the results

bool active = false;
std::vector<int> chunk_of;  // per rank: tasks per request (its OpenMP threads)

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void broadcast(std::string& bytes) {
  std::uint64_t n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  if (n) MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD);
}

// Tasks [first, first + count) of the batch on this process's threads.
void run_local(const Evolution& evo, const TaskBatch& batch, int first, int count,
               TaskResult* out) {
#pragma omp parallel for schedule(dynamic)
  for (int j = 0; j < count; ++j) out[j] = evo.run_task(batch, first + j);
}

class MpiDealer final : public TaskDealer {
 public:
  std::vector<TaskResult> run(const Evolution& evo, const TaskBatch& batch) const override {
    std::string bytes = encode_batch(batch);
    broadcast(bytes);
    const int n = batch.count, workers = size();
    std::vector<TaskResult> out(n);
    int next = 0, pending = 0;
    const auto deal = [&](int w) {
      if (next >= n) return;
      const int msg[2] = {next, std::min(chunk_of[w], n - next)};
      MPI_Send(msg, 2, MPI_INT, w, kTask, MPI_COMM_WORLD);
      next += msg[1];
      ++pending;
    };
    for (int round = 0; round < 2; ++round)  // two requests in flight: none waits for rank 0
      for (int w = 1; w < workers; ++w) deal(w);
    const auto take = [&](const MPI_Status& st) {
      int len = 0;
      MPI_Get_count(&st, MPI_BYTE, &len);
      std::string in(len, '\0');
      MPI_Recv(in.data(), len, MPI_BYTE, st.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      int first = 0;
      std::memcpy(&first, in.data(), sizeof first);
      const std::vector<TaskResult> got = decode_results(in.substr(sizeof first));
      for (std::size_t j = 0; j < got.size(); ++j) out[first + j] = got[j];
      --pending;
      deal(st.MPI_SOURCE);
    };
    while (next < n || pending > 0) {
      int ready = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &ready, &st);
      if (ready) {
        take(st);
      } else if (next < n) {  // rank 0 evaluates too, between the others' requests
        const int first = next, count = std::min(chunk_of[0], n - next);
        next += count;
        run_local(evo, batch, first, count, out.data() + first);
      } else {
        MPI_Probe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &st);
        take(st);
      }
    }
    const int done[2] = {0, 0};
    for (int w = 1; w < workers; ++w) MPI_Send(done, 2, MPI_INT, w, kTask, MPI_COMM_WORLD);
    return out;
  }
};

}  // namespace

Session::Session(int* argc, char*** argv) {
  if (!launched()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  active = true;
}

Session::~Session() {
  if (active) MPI_Finalize();
}

int rank() {
  int r = 0;
  if (active) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int s = 1;
  if (active) MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void abort(int code) {
  if (active) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void share_experiment(const Experiment& e) {
  // An experiment named without a folder ("e.yaml") has an empty base_dir: the current one.
  const std::filesystem::path base =
      e.base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(e.base_dir);
  std::string text = experiment_to_yaml(e), dir = base.string();
  broadcast(text);
  broadcast(dir);
  chunk_of.assign(size(), 1);
  int threads = omp_get_max_threads();
  MPI_Gather(&threads, 1, MPI_INT, chunk_of.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
}

void serve(const std::function<const Components&(const Experiment&)>& components_for) {
  std::string text, dir;
  broadcast(text);
  broadcast(dir);
  int threads = omp_get_max_threads();
  MPI_Gather(&threads, 1, MPI_INT, nullptr, 0, MPI_INT, 0, MPI_COMM_WORLD);
  const Experiment e = parse_experiment(text, "<the experiment of rank 0>", dir);
  const Evolution evo(e, components_for(e));
  for (;;) {
    std::string bytes;
    broadcast(bytes);
    if (bytes.empty()) return;  // the run is over
    const TaskBatch batch = decode_batch(bytes);
    for (;;) {
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[1] == 0) break;
      std::vector<TaskResult> results(msg[1]);
      run_local(evo, batch, msg[0], msg[1], results.data());
      std::string out(sizeof msg[0], '\0');
      std::memcpy(out.data(), &msg[0], sizeof msg[0]);
      out += encode_results(results);
      MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
    }
  }
}

std::unique_ptr<TaskDealer> make_dealer() {
  return std::make_unique<MpiDealer>();
}

void end_run() {
  if (size() < 2) return;
  std::string none;
  broadcast(none);
}

#else  // a build without MPI: one process

Session::Session(int*, char***) {}
Session::~Session() = default;
int rank() {
  return 0;
}
int size() {
  return 1;
}
void abort(int code) {
  std::exit(code);
}
void share_experiment(const Experiment&) {}
void serve(const std::function<const Components&(const Experiment&)>&) {}
std::unique_ptr<TaskDealer> make_dealer() {
  return nullptr;
}
void end_run() {}

#endif

}  // namespace animat::mpi
