#pragma once
// The two failure kinds a user must tell apart: bad input (exit 2) and a numerical method that did not
// converge (exit 3). Every stage throws one of these; the command line maps them to exit codes.
#include <stdexcept>
#include <string>

namespace helicoseir {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitInputError = 2;
inline constexpr int kExitConvergenceError = 3;

}  // namespace helicoseir
