// The one error type for bad user input (files, flags). Its message is a single line,
// "FILE:LINE:COL: KEY: what is wrong", ready to print; the CLI exits with code 2 on it.
#pragma once

#include <stdexcept>
#include <string>

namespace animat {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace animat
