// The module's numeric arguments pass the check of their CLI flag (base/number_check.h): the
// text Python writes for the number (str()) goes through the same function as the command
// line's, so a value is refused with the same words (animat.InputError, a ValueError); what is
// not a number at all (a bool, a text) is a TypeError.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "base/number_check.h"

namespace animat::python {

// `value` as an argument of option `o`, called `name` in the message (default: o.name).
double real_arg(const NumberOption& o, pybind11::handle value, std::string_view name = {});
int int_arg(const NumberOption& o, pybind11::handle value, std::string_view name = {});
std::uint64_t unsigned_arg(const NumberOption& o, pybind11::handle value,
                           std::string_view name = {});
// None stays nullopt.
std::optional<std::uint64_t> optional_unsigned_arg(const NumberOption& o, pybind11::handle value,
                                                   std::string_view name = {});

}  // namespace animat::python
