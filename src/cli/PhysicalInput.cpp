#include "cli/PhysicalInput.hpp"

#include "cli/Validators.hpp"
#include "common/Errors.hpp"

namespace helicoseir::cli {

void PhysicalInput::add_scale_options(CLI::App* command) {
  command->add_option("--length", scales.length, "chain length l in m (default 1)")->check(kPositive);
  command->add_option("--gravity", scales.gravity, "gravity g in m/s^2 (default 9.81)")
      ->check(kPositive);
}

void PhysicalInput::add_options(CLI::App* command) {
  auto* a = command->add_option("--alpha", alpha, "dimensionless frequency alpha = omega^2 l / g (> 0)")
                ->check(kPositive);
  auto* w = command->add_option("--omega", omega, "angular velocity omega in rad/s (> 0), with --length, --gravity")
                ->check(kPositive);
  a->excludes(w);
  w->excludes(a);
  add_scale_options(command);
}

double PhysicalInput::resolved_alpha() const {
  if (!alpha && !omega) throw InputError("give the rotation rate: --alpha A (dimensionless) or --omega W (rad/s)");
  return alpha ? *alpha : scales.alpha_from_omega(*omega);
}

}  // namespace helicoseir::cli
