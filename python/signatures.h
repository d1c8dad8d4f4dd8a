// Module functions whose docstring begins with a text signature, "name(a, b=1)\n--\n\n", made
// from their py::arg list: CPython reads it as __text_signature__, so inspect.signature() and
// help() show the parameters (pybind11's own signature line would hide it). The types are in
// the stubs shipped beside the module (__init__.pyi).
#pragma once

#include <pybind11/pybind11.h>

#include <deque>
#include <string>
#include <type_traits>
#include <utility>

namespace animat::python {

namespace detail {

// A default as inspect can read it back (a literal); other objects by their str().
inline std::string default_text(const pybind11::handle& v) {
  namespace py = pybind11;
  const bool literal = v.is_none() || py::isinstance<py::bool_>(v) || py::isinstance<py::int_>(v) ||
                       py::isinstance<py::float_>(v) || py::isinstance<py::str>(v) ||
                       py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v);
  return py::repr(literal ? v : py::str(v)).cast<std::string>();
}

template <typename Extra>
void add_parameter(std::string& sig, const Extra& extra) {
  if constexpr (std::is_same_v<Extra, pybind11::arg> || std::is_same_v<Extra, pybind11::arg_v>) {
    if (sig.back() != '(') sig += ", ";
    sig += extra.name;
    if constexpr (std::is_same_v<Extra, pybind11::arg_v>) {
      sig += '=';  // not "=" + text: GCC 12 warns of an overlap in that inlined insert at -O3
      sig += default_text(extra.value);
    }
  }
}

}  // namespace detail

// m.def(name, f, doc, extra...) with the text signature of extra's py::arg list.
template <typename F, typename... Extra>
void def_signed(pybind11::module_& m, const char* name, F&& f, const char* doc,
                const Extra&... extra) {
  // pybind11 keeps the docstring's pointer: the texts live as long as the process.
  static std::deque<std::string> docs;
  std::string sig = std::string(name) + "(";
  (detail::add_parameter(sig, extra), ...);
  docs.push_back(sig + ")\n--\n\n" + doc);
  pybind11::options options;
  options.disable_function_signatures();
  m.def(name, std::forward<F>(f), docs.back().c_str(), extra...);
}

}  // namespace animat::python
