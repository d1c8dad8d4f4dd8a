#include "engine/cli/cli_mpi.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <omp.h>

#include "base/first_error.h"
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

constexpr int kTask = 1;  // rank 0 -> a worker: {first task, count}; count 0 ends the batch
// A worker -> rank 0: the first task's index, then the results; or minus the signal that stopped
// the worker, with no results.
constexpr int kResult = 2;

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

// Tasks [first, first + count) of the batch on this process's threads. Once `stop` is set the
// tasks not yet begun are skipped (an evaluation under way ends first): false then. An exception
// of a task goes on from here, after the loop.
bool run_local(const Evolution& evo, const TaskBatch& batch, int first, int count, TaskResult* out,
               const std::atomic<int>& stop) {
  bool all = true;
  FirstError error;
#pragma omp parallel for schedule(dynamic) reduction(&& : all)
  for (int j = 0; j < count; ++j) {
    if (stop.load(std::memory_order_relaxed)) {
      all = false;
      continue;
    }
    error.run([&] { out[j] = evo.run_task(batch, first + j); });
  }
  error.rethrow();
  return all;
}

class MpiDealer final : public TaskDealer {
 public:
  explicit MpiDealer(std::atomic<int>& stop) : stop_(stop) {}

  std::vector<TaskResult> run(const Evolution& evo, const TaskBatch& batch) const override {
    std::string bytes = encode_batch(batch);
    broadcast(bytes);
    const int n = batch.count, workers = size();
    std::vector<TaskResult> out(n);
    int next = 0, pending = 0;
    bool complete = true;  // no task skipped
    const auto dealing = [&] { return next < n && !stop_.load(); };
    const auto deal = [&](int w) {
      if (!dealing()) return;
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
      --pending;
      if (first < 0) {  // that rank was sent a signal: the run stops with it
        int none = 0;
        stop_.compare_exchange_strong(none, -first);
        complete = false;
        return;
      }
      const std::vector<TaskResult> got = decode_results(in.substr(sizeof first));
      for (std::size_t j = 0; j < got.size(); ++j) out[first + j] = got[j];
      deal(st.MPI_SOURCE);
    };
    // Once stopped, only the answers to the requests in flight are awaited.
    while (dealing() || pending > 0) {
      int ready = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &ready, &st);
      if (ready) {
        take(st);
      } else if (dealing()) {  // rank 0 evaluates too, between the others' requests
        const int first = next, count = std::min(chunk_of[0], n - next);
        next += count;
        if (!run_local(evo, batch, first, count, out.data() + first, stop_)) complete = false;
      } else {
        MPI_Probe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &st);
        take(st);
      }
    }
    const int done[2] = {0, 0};
    for (int w = 1; w < workers; ++w) MPI_Send(done, 2, MPI_INT, w, kTask, MPI_COMM_WORLD);
    if (next < n || !complete) throw BatchAbandoned(stop_.load());
    return out;
  }

 private:
  std::atomic<int>& stop_;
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

void serve(const std::function<const Components&(const Experiment&)>& components_for,
           const std::atomic<int>& stop) {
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
    if (bytes.empty()) {  // the run is over
      int code = 0;
      MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (code) throw Ended{code};
      return;
    }
    const TaskBatch batch = decode_batch(bytes);
    for (;;) {
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[1] == 0) break;
      std::vector<TaskResult> results(msg[1]);
      const bool ran = run_local(evo, batch, msg[0], msg[1], results.data(), stop);
      const int head = ran ? msg[0] : -stop.load();
      std::string out(sizeof head, '\0');
      std::memcpy(out.data(), &head, sizeof head);
      if (ran) out += encode_results(results);
      MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
    }
  }
}

std::unique_ptr<TaskDealer> make_dealer(std::atomic<int>& stop) {
  return std::make_unique<MpiDealer>(stop);
}

void end_run(int code) {
  if (size() < 2) return;
  std::string none;
  broadcast(none);
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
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
void serve(const std::function<const Components&(const Experiment&)>&, const std::atomic<int>&) {}
std::unique_ptr<TaskDealer> make_dealer(std::atomic<int>&) {
  return nullptr;
}
void end_run(int) {}

#endif

}  // namespace animat::mpi
