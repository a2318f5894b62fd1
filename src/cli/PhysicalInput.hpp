#pragma once
// Dimensionless alpha or SI omega (with length and gravity): every command that needs a rotation rate
// accepts both, and reports SI values beside the dimensionless ones when SI input was given.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common/Limits.hpp"
#include "common/Scales.hpp"
#include "common/Stiffness.hpp"

namespace helicoseir::cli {

struct PhysicalInput {
  std::optional<double> alpha;
  std::optional<double> omega;
  PhysicalScales scales;

  // Adds --alpha, --omega, --length, --gravity (mutually exclusive --alpha / --omega).
  void add_options(CLI::App* command);
  void add_scale_options(CLI::App* command);
  bool si_given() const { return omega.has_value(); }
  // alpha = omega^2 l / g; InputError when neither was given or alpha > kMaxAlpha.
  double resolved_alpha() const;
  // alpha = omega^2 l / g for the SI rate `omega` given as `option`; InputError naming the option, the
  // value and the valid omega range when alpha > kMaxAlpha.
  double alpha_from_si(const std::string& option, double omega) const;
};

// What a command's chain is without --ea and --density, as --help states it; `bending`: it takes --ei.
struct StiffnessDefaults {
  std::string ea, density;
  bool bending;
};
// Adds --ea, --ei (with defaults.bending) and --density, in the one meaning of common/Stiffness.hpp.
void add_stiffness_options(CLI::App* command, StiffnessInput& stiffness, const StiffnessDefaults& defaults);

}  // namespace helicoseir::cli
