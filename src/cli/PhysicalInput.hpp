#pragma once
// Dimensionless alpha or SI omega (with length and gravity): every command that needs a rotation rate
// accepts both, and reports SI values beside the dimensionless ones when SI input was given.
#include <CLI/CLI.hpp>
#include <optional>

#include "common/Scales.hpp"

namespace helicoseir::cli {

struct PhysicalInput {
  std::optional<double> alpha;
  std::optional<double> omega;
  PhysicalScales scales;

  // Adds --alpha, --omega, --length, --gravity (mutually exclusive --alpha / --omega).
  void add_options(CLI::App* command);
  void add_scale_options(CLI::App* command);
  bool si_given() const { return omega.has_value(); }
  // alpha = omega^2 l / g; InputError when neither was given.
  double resolved_alpha() const;
};

}  // namespace helicoseir::cli
