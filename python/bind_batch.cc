// animat.evaluate_many: a population evaluated over the GA's thread pool (run_parallel of
// engine/evolution), each genome exactly as animat.evaluate would, into numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/evaluation/command_options.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evolution/evolution.h"
#include "python/bindings.h"
#include "python/interrupt.h"
#include "python/module_parts.h"
#include "python/option_args.h"
#include "python/signatures.h"

namespace animat::python {
namespace {

namespace py = pybind11;

// Each genome's evaluation seed: `seeds` (None: each genome's own, as animat.evaluate; one
// number: that for all; else one per genome).
std::vector<std::uint64_t> seeds_of(const std::vector<const GenomeRecord*>& genomes,
                                    py::handle seeds) {
  std::vector<std::uint64_t> out;
  const auto one = [](py::handle v) { return unsigned_arg(options::kEvalSeed, v, "seeds"); };
  if (seeds.is_none()) {
    for (const GenomeRecord* g : genomes) out.push_back(g->evaluation_seed().value_or(0));
  } else if (!py::isinstance<py::iterable>(seeds)) {
    out.assign(genomes.size(), one(seeds));
  } else {
    for (py::handle v : seeds) out.push_back(one(v));
    if (out.size() != genomes.size())
      throw InputError(fmt::format("seeds: {} seeds for {} genomes", out.size(), genomes.size()));
  }
  return out;
}

template <typename T, typename Field>
py::array_t<T> column(const std::vector<Evaluation>& all, Field field) {
  py::array_t<T> out(static_cast<py::ssize_t>(all.size()));
  T* v = out.mutable_data();
  for (const Evaluation& e : all) *v++ = static_cast<T>(field(e));
  return out;
}

template <typename T, std::size_t N>
py::array_t<T> rows(const std::vector<Evaluation>& all, std::array<T, N> Evaluation::*field) {
  py::array_t<T> out({static_cast<py::ssize_t>(all.size()), static_cast<py::ssize_t>(N)});
  T* v = out.mutable_data();
  for (const Evaluation& e : all) v = std::copy((e.*field).begin(), (e.*field).end(), v);
  return out;
}

py::dict evaluate_many(const std::vector<const GenomeRecord*>& genomes, const Experiment& e,
                       py::handle seeds_arg, py::handle threads_arg) {
  const std::vector<std::uint64_t> seeds = seeds_of(genomes, seeds_arg);
  const int threads = threads_arg.is_none() ? 0 : int_arg(options::kThreads, threads_arg);
  std::vector<Evaluation> all(genomes.size());
  {
    const py::gil_scoped_release free;
    const auto in_use = plugins_in_use();
    // Configured once, as the GA's are for a whole run: the same numbers as parts made per call.
    const std::unique_ptr<const Parts> parts = components().parts(e);
    run_parallel(static_cast<int>(genomes.size()), threads, [&](int k) {
      all[k] = evaluate(genomes[k]->genome, e, *parts, seeds[k]);
      check_signals();
    });
  }
  py::dict out;
  out["fitness"] = column<double>(all, [](const Evaluation& v) { return v.fitness; });
  out["viable"] = column<bool>(all, [](const Evaluation& v) { return v.viable; });
  out["displacement"] = column<double>(all, [](const Evaluation& v) { return v.displacement; });
  out["remaining"] = rows(all, &Evaluation::remaining);
  out["food_steps"] = rows(all, &Evaluation::food_steps);
  out["cells"] = column<int>(all, [](const Evaluation& v) { return v.cells; });
  out["chambers"] = column<int>(all, [](const Evaluation& v) { return v.chambers; });
  out["line"] = column<bool>(all, [](const Evaluation& v) { return v.line; });
  out["simulated_steps"] =
      column<long long>(all, [](const Evaluation& v) { return v.simulated_steps; });
  py::list reasons;
  for (const Evaluation& v : all) reasons.append(v.reason);
  out["reason"] = reasons;
  out["seed"] = py::array_t<std::uint64_t>(static_cast<py::ssize_t>(seeds.size()), seeds.data());
  return out;
}

}  // namespace

void bind_evaluate_many(py::module_& m) {
  def_signed(m, "evaluate_many", &evaluate_many,
             "Evaluate genomes in parallel, each as animat.evaluate would (the same numbers for "
             "any thread count), over the GA's worker threads (threads: default all, as "
             "set_threads). seeds: None (each genome's origin.evaluation_seed, else 0), one "
             "seed for all, or one per genome. Returns a dict of numpy arrays, one entry per "
             "genome: fitness, viable, displacement, remaining and food_steps (n x 4: one column "
             "per food test), cells, chambers, line, simulated_steps, seed, and reason (a list). "
             "Ctrl-C stops it.",
             py::arg("genomes"), py::arg("experiment"), py::arg("seeds") = py::none(),
             py::arg("threads") = py::none());
}

}  // namespace animat::python
