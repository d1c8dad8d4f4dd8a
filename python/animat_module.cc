// `import animat` (python/animat/__init__.py) imports this, animat._animat: the library's
// experiments, genomes, evaluation, assay and replay from Python (docs/python.md). Bad input
// raises animat.InputError (a ValueError) with the library's one-line message, as the CLI
// prints it.
#include <pybind11/pybind11.h>

#include "base/input_error.h"
#include "python/bindings.h"

PYBIND11_MODULE(_animat, m) {
  namespace py = pybind11;
  m.doc() =
      "Soft-bodied animats grown and driven by a gene regulatory network: experiments, genomes, "
      "evaluation, the chemotaxis assay and replays (docs/python.md).";
  m.attr("__version__") = ANIMAT_VERSION;
  py::register_exception<animat::InputError>(m, "InputError", PyExc_ValueError);
  animat::python::bind_genomes(m);
  animat::python::bind_inputs(m);
  animat::python::bind_runs(m);
  animat::python::bind_evaluate_many(m);
}
