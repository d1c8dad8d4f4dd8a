// Evaluation, assay and replay of a genome under an experiment, with numpy arrays out.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/evaluation/assay.h"
#include "engine/evaluation/body_shape.h"
#include "engine/evaluation/command_options.h"
#include "engine/evaluation/evaluator.h"
#include "engine/studies/robustness.h"
#include "engine/view/replay.h"
#include "python/bindings.h"
#include "python/interrupt.h"
#include "python/module_parts.h"
#include "python/option_args.h"
#include "python/signatures.h"

namespace animat::python {
namespace {

namespace py = pybind11;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// As the CLI: the genome's recorded evaluation seed unless one is given, else 0.
std::uint64_t eval_seed_of(const GenomeRecord& g, std::optional<std::uint64_t> seed) {
  return seed.value_or(g.evaluation_seed().value_or(0));
}

struct AssayResult {
  Assay assay;
  AssayParams params;
};

template <typename T, std::size_t N>
py::array_t<T> array_of(const std::array<T, N>& a) {
  return py::array_t<T>(N, a.data());
}

// Per-cell data of a phase as frames x (most cells) [x width], NaN beyond a frame's cells (a
// developing body has fewer). value(c, k): component k of cell c of the concatenated frames.
template <typename Value>
py::array_t<double> per_cell(const ReplayPhase& p, std::optional<int> width, Value value) {
  const int cells = p.cells.empty() ? 0 : *std::ranges::max_element(p.cells);
  const int w = width.value_or(1);
  std::vector<py::ssize_t> shape{p.frames(), cells};
  if (width) shape.push_back(w);
  py::array_t<double> out(shape);
  double* v = out.mutable_data();
  for (int f = 0; f < p.frames(); ++f)
    for (int i = 0; i < cells; ++i)
      for (int k = 0; k < w; ++k) *v++ = i < p.cells[f] ? value(p.first[f] + i, k) : kNaN;
  return out;
}

py::array_t<double> positions(const ReplayPhase& p) {
  return per_cell(p, 2, [&](int c, int k) { return k == 0 ? p.x[c] : p.y[c]; });
}

py::array_t<double> activation(const ReplayPhase& p) {
  return per_cell(p, std::nullopt, [&](int c, int) { return p.activation[c]; });
}

py::array_t<double> state(const ReplayPhase& p, const ReplayChannels& ch) {
  const int n = static_cast<int>(ch.names.size());
  return per_cell(p, n, [&](int c, int k) {
    return p.state[static_cast<std::size_t>(c) * n + k] / 255.0 * ch.max[k];
  });
}

py::array_t<double> centre_of_mass(const ReplayPhase& p) {
  py::array_t<double> out({p.frames(), 2});
  auto v = out.mutable_unchecked<2>();
  for (int f = 0; f < p.frames(); ++f) {
    double cx = 0, cy = 0;
    for (int i = 0; i < p.cells[f]; ++i) cx += p.x[p.first[f] + i], cy += p.y[p.first[f] + i];
    v(f, 0) = cx / p.cells[f];
    v(f, 1) = cy / p.cells[f];
  }
  return out;
}

py::list topologies(const ReplayPhase& p) {
  py::list out;
  for (const ReplayTopology& t : p.topologies) {
    py::dict d;
    py::array_t<int> springs({static_cast<int>(t.springs.size() / 2), 2}, t.springs.data());
    d["springs"] = springs;
    d["outline"] = py::array_t<int>(t.outline.size(), t.outline.data());
    d["chambers"] = t.chambers;
    out.append(d);
  }
  return out;
}

// A replay's phases are parts of it, alive while it is.
constexpr auto kPart = py::return_value_policy::reference_internal;

const ReplayPhase& phase_named(const Replay& r, const std::string& name) {
  for (const ReplayPhase& p : r.phases)
    if (p.name == name) return p;
  throw py::key_error(fmt::format("no phase '{}'", name));
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<Evaluation>(m, "Evaluation", "What one evaluation measured (docs/model.md, 10).")
      .def_readonly("viable", &Evaluation::viable)
      .def_readonly("reason", &Evaluation::reason, "why not viable; empty if viable")
      .def_readonly("fitness", &Evaluation::fitness, "Eq. 1")
      .def_readonly("displacement", &Evaluation::displacement, "u, test 1")
      .def_property_readonly(
          "remaining", [](const Evaluation& e) { return array_of(e.remaining); },
          "u, d_n of each food test")
      .def_property_readonly(
          "food_steps", [](const Evaluation& e) { return array_of(e.food_steps); },
          "t_n: steps of each food test")
      .def_readonly("cells", &Evaluation::cells)
      .def_readonly("chambers", &Evaluation::chambers, "of the adult as grown")
      .def_readonly("line", &Evaluation::line, "it grew a line (docs/model.md, section 4)")
      .def_readonly("simulated_steps", &Evaluation::simulated_steps)
      .def("__repr__", [](const Evaluation& e) {
        return e.viable ? fmt::format("<animat.Evaluation fitness {:.17g}, {} cells>", e.fitness,
                                      e.cells)
                        : fmt::format("<animat.Evaluation not viable: {}>", e.reason);
      });

  def_signed(
      m, "evaluate",
      [](const GenomeRecord& g, const Experiment& e, py::handle seed_arg) {
        const auto seed = optional_unsigned_arg(options::kEvalSeed, seed_arg, "seed");
        const py::gil_scoped_release free;
        const auto in_use = plugins_in_use();
        return evaluate(g.genome, e, components(), eval_seed_of(g, seed));
      },
      "Evaluate a genome as the GA does. seed places the food particles (default: the "
      "genome's origin.evaluation_seed, else 0).",
      py::arg("genome"), py::arg("experiment"), py::arg("seed") = py::none());

  py::class_<AssaySide>(m, "AssaySide",
                        "One side's held-out placements, with the signal and blind.")
      .def_readonly("placements", &AssaySide::placements)
      .def_readonly("reach_signal", &AssaySide::reach_signal)
      .def_readonly("reach_blind", &AssaySide::reach_blind)
      .def_readonly("final_signal", &AssaySide::final_signal)
      .def_readonly("final_blind", &AssaySide::final_blind)
      .def_readonly("closed_signal", &AssaySide::closed_signal)
      .def_readonly("closed_blind", &AssaySide::closed_blind)
      .def_readonly("path_signal", &AssaySide::path_signal)
      .def_readonly("path_blind", &AssaySide::path_blind)
      .def_readonly("turn_signal", &AssaySide::turn_signal)
      .def_readonly("turn_blind", &AssaySide::turn_blind)
      .def_readonly("travel_reached", &AssaySide::travel_reached);

  py::class_<BodyShape>(m, "BodyShape",
                        "A grown body's shape: cells, chambers, extent along and across its "
                        "principal axis (u, cell centres) and a class (line, chain, chambered).")
      .def_readonly("cells", &BodyShape::cells)
      .def_readonly("chambers", &BodyShape::chambers)
      .def_readonly("along", &BodyShape::along, "u")
      .def_readonly("across", &BodyShape::across, "u")
      .def_property_readonly(
          "kind", [](const BodyShape& b) { return std::string(shape_class_name(b.kind)); },
          "line (no chamber, every cell on the axis), chain (no chamber) or chambered")
      .def("__repr__",
           [](const BodyShape& b) { return fmt::format("<animat.BodyShape {}>", shape_line(b)); });

  def_signed(
      m, "body_shape",
      [](const GenomeRecord& g, const Experiment& e) {
        const py::gil_scoped_release free;
        const auto in_use = plugins_in_use();
        return grown_shape(g.genome, e, components());
      },
      "The shape of the body a genome grows under an experiment (at maturation).",
      py::arg("genome"), py::arg("experiment"));

  py::class_<AssayResult>(m, "Assay", "The chemotaxis assay of a genome (animat assay).")
      .def_property_readonly("evaluation", [](const AssayResult& r) { return r.assay.evaluation; })
      .def_property_readonly("verdict", [](const AssayResult& r) { return r.assay.verdict; })
      .def_property_readonly("swims", [](const AssayResult& r) { return r.assay.swims; })
      .def_property_readonly("chemotactic",
                             [](const AssayResult& r) { return r.assay.chemotactic; })
      .def_property_readonly(
          "body_length", [](const AssayResult& r) { return r.assay.body_length; }, "u")
      .def_property_readonly(
          "shape", [](const AssayResult& r) { return r.assay.shape; }, "the body as grown")
      .def_property_readonly("left", [](const AssayResult& r) { return r.assay.sides[0]; })
      .def_property_readonly("right", [](const AssayResult& r) { return r.assay.sides[1]; })
      .def_property_readonly("forage_signal",
                             [](const AssayResult& r) { return r.assay.forage_signal; })
      .def_property_readonly("forage_blind",
                             [](const AssayResult& r) { return r.assay.forage_blind; })
      .def_property_readonly("behaviour",
                             [](const AssayResult& r) { return r.assay.behaviour.name; })
      .def_property_readonly(
          "csv", [](const AssayResult& r) { return assay_csv(r.assay); },
          "one row per placement, as `animat assay --csv` writes")
      .def_property_readonly(
          "report", [](const AssayResult& r) { return assay_report(r.assay, r.params); },
          "the report `animat assay` prints")
      .def("__repr__", [](const AssayResult& r) {
        return fmt::format("<animat.Assay {}>", assay_verdict_line(r.assay));
      });

  const AssayParams d;
  def_signed(
      m, "assay",
      [](const GenomeRecord& g, const Experiment& e, py::handle placements, py::handle seed,
         py::handle eval_seed, py::handle min_reach, py::handle min_advantage,
         py::handle min_travel, py::handle min_lengths, py::handle max_lengths,
         bool experiment_geometry, py::handle forage_tests) {
        using namespace options;
        AssayResult r;
        AssayParams& a = r.params;
        a.placements = int_arg(kPlacements, placements);
        a.seed = unsigned_arg(kAssaySeed, seed);
        const auto own_eval_seed = optional_unsigned_arg(kEvalSeed, eval_seed);
        a.min_reach = real_arg(kMinReach, min_reach);
        a.min_advantage = real_arg(kMinAdvantage, min_advantage);
        a.min_travel = real_arg(kMinTravel, min_travel);
        a.min_lengths = real_arg(kMinLengths, min_lengths);
        a.max_lengths = real_arg(kMaxLengths, max_lengths);
        a.experiment_geometry = experiment_geometry;
        a.forage_tests = int_arg(kForageTests, forage_tests);
        const auto name = [](const NumberOption& o) { return std::string(o.name); };
        if (const auto bad = assay_params_problem(a, name)) throw InputError(*bad);
        a.checkpoint = check_signals;
        const py::gil_scoped_release free;
        const auto in_use = plugins_in_use();
        r.assay = run_assay(g.genome, e, components(), eval_seed_of(g, own_eval_seed), a);
        r.params.checkpoint = nullptr;
        return r;
      },
      "The chemotaxis assay, as `animat assay`, whose flags the arguments are, with the same "
      "checks: seed places the held-out food particles, eval_seed those of the score card's "
      "evaluation (default: the genome's origin.evaluation_seed, else 0). Ctrl-C stops it.",
      py::arg("genome"), py::arg("experiment"), py::arg("placements") = d.placements,
      py::arg("seed") = d.seed, py::arg("eval_seed") = py::none(),
      py::arg("min_reach") = d.min_reach, py::arg("min_advantage") = d.min_advantage,
      py::arg("min_travel") = d.min_travel, py::arg("min_lengths") = d.min_lengths,
      py::arg("max_lengths") = d.max_lengths, py::arg("experiment_geometry") = false,
      py::arg("forage_tests") = d.forage_tests);

  py::class_<RobustnessLevel>(m, "RobustnessLevel",
                              "One size of a robustness sweep: per draw, both sides together")
      .def_readonly("value", &RobustnessLevel::value, "the size, as --set takes it")
      .def_readonly("size", &RobustnessLevel::size, "the size as a number")
      .def_property_readonly(
          "reach_signal",
          [](const RobustnessLevel& l) {
            return py::array_t<double>(l.reach_signal.size(), l.reach_signal.data());
          },
          "reach rate with the signal, per draw")
      .def_property_readonly(
          "reach_blind",
          [](const RobustnessLevel& l) {
            return py::array_t<double>(l.reach_blind.size(), l.reach_blind.data());
          },
          "reach rate blind, per draw")
      .def_property_readonly(
          "turn_signal",
          [](const RobustnessLevel& l) {
            return py::array_t<double>(l.turn_signal.size(), l.turn_signal.data());
          },
          "turn toward the food with the signal (deg) per draw, NaN where not viable")
      .def_readonly("chemotactic", &RobustnessLevel::chemotactic, "draws found chemotactic")
      .def_readonly("swims", &RobustnessLevel::swims, "draws that swim")
      .def_readonly("not_viable", &RobustnessLevel::not_viable, "draws not viable");

  py::class_<Robustness>(m, "Robustness", "A robustness sweep (animat robustness)")
      .def_readonly("key", &Robustness::key)
      .def_readonly("first_seed", &Robustness::first_seed, "perturbation.seed of the first draw")
      .def_readonly("draws", &Robustness::draws)
      .def_readonly("levels", &Robustness::levels)
      .def_property_readonly("table", &robustness_table, "the table `animat robustness` prints")
      .def_property_readonly("csv", &robustness_csv, "one row per size and draw, as --csv writes")
      .def("svg", &robustness_svg, "the curves, as --svg writes", py::arg("title") = "")
      .def("__repr__", [](const Robustness& r) {
        return fmt::format("<animat.Robustness {} at {} sizes, {} draws each>", r.key,
                           r.levels.size(), r.draws);
      });

  def_signed(
      m, "robustness",
      [](const GenomeRecord& g, const Experiment& e, const std::string& sweep, py::handle draws,
         py::handle placements, py::handle seed, py::handle eval_seed) {
        using namespace options;
        AssayParams a;
        a.placements = int_arg(kPlacements, placements);
        a.seed = unsigned_arg(kAssaySeed, seed);
        const auto own_eval_seed = optional_unsigned_arg(kEvalSeed, eval_seed);
        const auto name = [](const NumberOption& o) { return std::string(o.name); };
        if (const auto bad = assay_params_problem(a, name)) throw InputError(*bad);
        const RobustnessParams r = parse_sweep(sweep, int_arg(kDraws, draws), "sweep");
        check_robustness_params(e, r);
        a.checkpoint = check_signals;
        const py::gil_scoped_release free;
        const auto in_use = plugins_in_use();
        return run_robustness(g.genome, e, components(), eval_seed_of(g, own_eval_seed), a, r);
      },
      "The assay at each size of a perturbation, as `animat robustness --sweep KEY=V1,V2,...`, "
      "whose flags the arguments are, with the same checks: draws per size, each with "
      "perturbation.seed one more than the last. Ctrl-C stops it.",
      py::arg("genome"), py::arg("experiment"), py::arg("sweep"), py::arg("draws") = 5,
      py::arg("placements") = d.placements, py::arg("seed") = d.seed,
      py::arg("eval_seed") = py::none());

  py::class_<ReplayPhase>(m, "ReplayPhase",
                          "One phase of a replay (development, test 1 ... test 5), frame by frame")
      .def_readonly("name", &ReplayPhase::name)
      .def_readonly("summary", &ReplayPhase::summary, "what the phase measured")
      .def_property_readonly(
          "food",
          [](const ReplayPhase& p) -> py::object {
            if (!p.food) return py::none();
            return py::make_tuple(p.food->x, p.food->y);
          },
          "u, the food particle (x, y) of a food test, else None")
      .def_property_readonly("frames", &ReplayPhase::frames)
      .def_property_readonly(
          "step",
          [](const ReplayPhase& p) { return py::array_t<int>(p.step.size(), p.step.data()); },
          "frames: the step within the phase of each frame")
      .def_property_readonly(
          "cells",
          [](const ReplayPhase& p) { return py::array_t<int>(p.cells.size(), p.cells.data()); },
          "frames: cells of each frame")
      .def_property_readonly("positions", &positions,
                             "frames x cells x 2, u (recorded as float32); NaN beyond a frame's "
                             "cells")
      .def_property_readonly("activation", &activation,
                             "frames x cells: expansion - contraction; NaN beyond a frame's cells")
      .def_property_readonly("centre_of_mass", &centre_of_mass, "frames x 2, u")
      .def_property_readonly(
          "topology",
          [](const ReplayPhase& p) {
            return py::array_t<int>(p.topology.size(), p.topology.data());
          },
          "frames: index into topologies")
      .def_property_readonly("topologies", &topologies,
                             "distinct spring layouts: springs (n x 2 cells), outline (spring "
                             "indices), chambers (lists of cells)")
      .def("__repr__", [](const ReplayPhase& p) {
        return fmt::format("<animat.ReplayPhase '{}': {} frames, {}>", p.name, p.frames(),
                           p.summary);
      });

  py::class_<Replay>(m, "Replay", "A genome's evaluation re-simulated and recorded.")
      .def_readonly("title", &Replay::title)
      .def_readonly("evaluation", &Replay::evaluation)
      .def_readonly("experiment", &Replay::experiment)
      .def_readonly("backend", &Replay::backend)
      .def_readonly("controller", &Replay::controller)
      .def_readonly("stride", &Replay::stride, "steps between frames")
      .def_readonly("cell_radius", &Replay::cell_radius)
      .def_readonly("food_radius", &Replay::food_radius)
      .def_readonly("signal_range", &Replay::signal_range)
      .def_property_readonly(
          "channels", [](const Replay& r) { return r.channels.names; },
          "names of the per-cell state rows of ReplayPhase.state")
      .def_property_readonly(
          "channel_max", [](const Replay& r) { return r.channels.max; },
          "per channel, the value that the top of its 8-bit range stands for")
      .def_property_readonly("phases",
                             [](py::object self) {
                               py::list out;
                               for (const ReplayPhase& p : self.cast<const Replay&>().phases)
                                 out.append(py::cast(&p, kPart, self));
                               return out;
                             })
      .def(
          "phase",
          [](py::object self, const std::string& name) {
            return py::cast(&phase_named(self.cast<const Replay&>(), name), kPart, self);
          },
          py::arg("name"))
      .def(
          "state",
          [](const Replay& r, const std::string& name) {
            return state(phase_named(r, name), r.channels);
          },
          py::arg("phase"),
          "frames x cells x channels of a phase: GRN inputs, kept products and outputs, "
          "recorded in 8 bits of channel_max; NaN beyond a frame's cells")
      .def("__repr__", [](const Replay& r) {
        return fmt::format("<animat.Replay under {}: {} phases, a frame every {} steps>",
                           r.experiment, r.phases.size(), r.stride);
      });

  def_signed(
      m, "replay",
      [](const GenomeRecord& g, const Experiment& e, py::handle seed_arg, py::handle stride_arg) {
        const auto seed = optional_unsigned_arg(options::kEvalSeed, seed_arg, "seed");
        const int stride = int_arg(options::kStride, stride_arg);
        const py::gil_scoped_release free;
        const auto in_use = plugins_in_use();
        Replay r = record_replay(g.genome, e, components(), eval_seed_of(g, seed), stride);
        r.title = fmt::format("{} under {}", g.source, e.name);
        return r;
      },
      "Re-simulate a genome's whole evaluation (every phase, also of a genome that fails "
      "viability) and record a frame every `stride` steps and at each phase's last step.",
      py::arg("genome"), py::arg("experiment"), py::arg("seed") = py::none(),
      py::arg("stride") = 1);

  def_signed(
      m, "set_threads",
      [](py::handle n) { omp_set_num_threads(int_arg(options::kThreads, n, "n")); },
      "Worker threads of evaluations and assays (default: all cores), as --threads.", py::arg("n"));
}

}  // namespace animat::python
