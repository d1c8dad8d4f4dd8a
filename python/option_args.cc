#include "python/option_args.h"

#include <cstdlib>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat::python {
namespace {

namespace py = pybind11;

// The checked text of `value`.
std::string checked_text(const NumberOption& o, py::handle value, std::string_view name) {
  const std::string_view called = name.empty() ? o.name : name;
  static const py::object real = py::module_::import("numbers").attr("Real");
  if (PyBool_Check(value.ptr()) || !py::isinstance(value, real))
    throw py::type_error(
        fmt::format("{}: expected a number, not {}", called,
                    py::str(py::type::of(value).attr("__name__")).cast<std::string>()));
  std::string text = py::str(value);
  if (const auto bad = option_problem(o, text))
    throw InputError(fmt::format("{}: {}", called, *bad));
  return text;
}

}  // namespace

double real_arg(const NumberOption& o, py::handle value, std::string_view name) {
  return std::strtod(checked_text(o, value, name).c_str(), nullptr);
}

int int_arg(const NumberOption& o, py::handle value, std::string_view name) {
  return static_cast<int>(std::strtoll(checked_text(o, value, name).c_str(), nullptr, 10));
}

std::uint64_t unsigned_arg(const NumberOption& o, py::handle value, std::string_view name) {
  return std::strtoull(checked_text(o, value, name).c_str(), nullptr, 10);
}

std::optional<std::uint64_t> optional_unsigned_arg(const NumberOption& o, py::handle value,
                                                   std::string_view name) {
  if (value.is_none()) return std::nullopt;
  return unsigned_arg(o, value, name);
}

}  // namespace animat::python
