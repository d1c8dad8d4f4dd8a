// Genomes from Python: the class, its elements as a numpy structured array (read, and a genome
// made from one), and the GA's mutation and crossover (genome/genome_operators.h), seeded
// explicitly, so that an optimiser written in Python can run the GA's loop.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/rng.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/command_options.h"
#include "genome/genome_operators.h"
#include "python/bindings.h"
#include "python/option_args.h"
#include "python/signatures.h"

namespace animat::python {
namespace {

namespace py = pybind11;

// One row of Genome.elements: type is the index of its letter in ELEMENT_TYPES ("PTDIO").
struct ElementRow {
  std::uint8_t type;
  std::int8_t sign;
  std::uint8_t role;
  double x, y;
};

constexpr const char* kTypeLetters = "PTDIO";

using ElementArray = py::array_t<ElementRow, py::array::c_style | py::array::forcecast>;

ElementArray elements_of(const Genome& g) {
  ElementArray out(static_cast<py::ssize_t>(g.elements.size()));
  ElementRow* row = out.mutable_data();
  for (const Element& e : g.elements)
    *row++ = {static_cast<std::uint8_t>(e.type), e.sign, e.role, e.coords[0], e.coords[1]};
  return out;
}

// A genome of the rows, refused as a genome file with the same elements would be.
GenomeRecord from_elements(const ElementArray& rows, const std::string& source) {
  if (rows.ndim() != 1)
    throw InputError(fmt::format("elements: expected one dimension, not {}", rows.ndim()));
  GenomeRecord g;
  g.source = source;
  const ElementRow* row = rows.data();
  for (py::ssize_t k = 0; k < rows.shape(0); ++k, ++row) {
    if (row->type > static_cast<std::uint8_t>(ElementType::kOutput))
      throw InputError(fmt::format("elements: element {}: type {} is not one of 0-4 ({})", k,
                                   row->type, kTypeLetters));
    g.genome.elements.push_back(
        {static_cast<ElementType>(row->type), row->sign, row->role, {row->x, row->y}});
  }
  if (const auto bad = find_invalid(g.genome)) throw InputError("elements: " + *bad);
  return g;
}

GenomeRecord made(Genome genome, std::string source) {
  GenomeRecord g;
  g.genome = std::move(genome);
  g.source = std::move(source);
  return g;
}

}  // namespace

void bind_genomes(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(ElementRow, type, sign, role, x, y);
  m.attr("ELEMENT_DTYPE") = py::dtype::of<ElementRow>();
  m.attr("ELEMENT_TYPES") = kTypeLetters;

  py::class_<GenomeRecord>(m, "Genome", "A genome (format: animat-genome) and its origin.")
      .def(py::init(&from_elements), py::arg("elements"), py::arg("source") = "<elements>",
           "A genome of a structured array of dtype ELEMENT_DTYPE (as Genome.elements gives).")
      .def("__len__", [](const GenomeRecord& g) { return g.genome.elements.size(); })
      .def_readonly("source", &GenomeRecord::source)
      .def_property_readonly(
          "elements", [](const GenomeRecord& g) { return elements_of(g.genome); },
          "a copy of the elements, a structured array of dtype ELEMENT_DTYPE: type (index into "
          "ELEMENT_TYPES, 'PTDIO'), sign (+1, -1), role (of an I or O element, else 0), x, y")
      .def_property_readonly(
          "origin",
          [](const GenomeRecord& g) {
            py::dict d;
            for (const auto& [k, v] : g.origin) d[py::str(k)] = v;
            return d;
          },
          "the file's origin: mapping (texts), e.g. fitness, evaluation_seed, experiment")
      .def_property_readonly("recorded_fitness", &GenomeRecord::recorded_fitness,
                             "origin.fitness as a number, or None")
      .def_property_readonly(
          "evaluation_seed", &GenomeRecord::evaluation_seed,
          "origin.evaluation_seed (the seed that placed its food particles), or None")
      .def("to_yaml", [](const GenomeRecord& g) { return genome_to_yaml(g.genome, g.origin); })
      .def("__eq__",
           [](const GenomeRecord& a, const GenomeRecord& b) { return a.genome == b.genome; })
      .def("__repr__", [](const GenomeRecord& g) {
        return fmt::format("<animat.Genome of {} elements from {}>", g.genome.elements.size(),
                           g.source);
      });

  def_signed(
      m, "mutate",
      [](const GenomeRecord& g, const Experiment& e, py::handle seed) {
        const std::uint64_t s = unsigned_arg(options::kGenomeSeed, seed);
        Rng rng(s);
        Genome out = g.genome;
        mutate(out, e.ga.mutation, rng);
        return made(std::move(out), fmt::format("<mutant of {}, seed {}>", g.source, s));
      },
      "A mutant of a genome, by the GA's mutation under the experiment's ga.mutation.*: "
      "duplication and deletion of a segment, then point mutations, from the seed alone.",
      py::arg("genome"), py::arg("experiment"), py::arg("seed"));
  def_signed(
      m, "crossover",
      [](const GenomeRecord& a, const GenomeRecord& b, const Experiment& e, py::handle seed) {
        const std::uint64_t s = unsigned_arg(options::kGenomeSeed, seed);
        Rng rng(s);
        return made(crossover(a.genome, b.genome, e.ga.mutation, rng),
                    fmt::format("<crossover of {} and {}, seed {}>", a.source, b.source, s));
      },
      "The GA's multipoint crossover of two genomes (ga.mutation.crossover_points cut points "
      "at the same relative places in both), from the seed alone.",
      py::arg("a"), py::arg("b"), py::arg("experiment"), py::arg("seed"));
}

}  // namespace animat::python
