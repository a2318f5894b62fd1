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

}  // namespace helicoseir::cli
