#include "cli/PhysicalInput.hpp"

#include "cli/Validators.hpp"
#include "common/RotationRate.hpp"

namespace helicoseir::cli {

void PhysicalInput::add_scale_options(CLI::App* command) {
  command->add_option("--length", scales.length, "chain length l in m (default 1)")->transform(kPositive);
  command->add_option("--gravity", scales.gravity, "gravity g in m/s^2 (default 9.81)")
      ->transform(kPositive);
}

void PhysicalInput::add_options(CLI::App* command) {
  auto* a = command->add_option("--alpha", alpha, "dimensionless frequency alpha = omega^2 l / g, 0 < alpha <= 1e4")
                ->transform(number_in(0.0, kMaxAlpha, "0 < alpha <= 1e4"));
  auto* w = command->add_option("--omega", omega, "angular velocity omega in rad/s (> 0), with --length, --gravity")
                ->transform(kPositive);
  a->excludes(w);
  w->excludes(a);
  add_scale_options(command);
}

double PhysicalInput::resolved_alpha() const { return helicoseir::resolved_alpha(alpha, omega, scales); }

double PhysicalInput::alpha_from_si(const std::string& option, double omega) const {
  return helicoseir::alpha_from_si(scales, option, omega);
}

void add_stiffness_options(CLI::App* command, StiffnessInput& stiffness, const StiffnessDefaults& defaults) {
  // One wording in every command, as common/Stiffness.hpp defines the meaning.
  command->add_option("--ea", stiffness.ea, "axial stiffness EA/(mu g l), dimensionless; EA in N with --density; > 0 "
                      "(default: " + defaults.ea + ")")->transform(kPositive);
  if (defaults.bending) {
    command->add_option("--ei", stiffness.ei, "bending stiffness EI/(mu g l^3), dimensionless; EI in N m^2 with "
                        "--density; >= 0 (default 0)")->transform(number_at_least(0.0, ">= 0"));
  }
  const std::string si = defaults.bending ? "--ea and --ei are then SI (N, N m^2)" : "--ea is then SI (N)";
  command->add_option("--density", stiffness.density, "linear density mu in kg/m, > 0: " + si + ", converted with "
                      "--length and --gravity (default: " + defaults.density + ")")->transform(kPositive);
}

}  // namespace helicoseir::cli
