#include "common/RotationRate.hpp"

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"

namespace helicoseir {

double alpha_from_si(const PhysicalScales& scales, const std::string& option, double omega) {
  const double a = scales.alpha_from_omega(omega);
  if (!(a <= kMaxAlpha)) {
    throw InputError(option + " " + format_number(omega) + " rad/s is out of range: with l = " +
                     format_number(scales.length) + " m and g = " + format_number(scales.gravity) +
                     " m/s^2 it gives alpha = " + format_number(a, 6) + "; valid: 0 < omega <= " +
                     format_number(scales.omega_from_alpha(kMaxAlpha), 6) + " rad/s (alpha <= 1e4)");
  }
  return a;
}

double resolved_alpha(const std::optional<double>& alpha, const std::optional<double>& omega,
                      const PhysicalScales& scales) {
  if (!alpha && !omega) throw InputError("give the rotation rate: --alpha A (dimensionless) or --omega W (rad/s)");
  return alpha ? *alpha : alpha_from_si(scales, "--omega", *omega);
}

}  // namespace helicoseir
