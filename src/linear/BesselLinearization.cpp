#include "linear/BesselLinearization.hpp"

#include <cmath>
#include <limits>
#include <gsl/gsl_sf_bessel.h>
#include <string>

#include "common/Errors.hpp"

namespace helicoseir::linear {

double bessel_zero_j0(int n) {
  if (n < 1) throw InputError("mode " + std::to_string(n) + " does not exist: modes start at 1");
  // GSL's zeros are several ulps off (j02 = 5.5200781102863044, the zero is ...3106): one Newton step on J0
  // (J0' = -J1) brings them to the rounding of the true zero.
  const double j = gsl_sf_bessel_zero_J0(static_cast<unsigned>(n));
  return j + gsl_sf_bessel_J0(j) / gsl_sf_bessel_J1(j);
}

double critical_alpha(int n) {
  const double j = bessel_zero_j0(n);
  return 0.25 * j * j;
}

double hanging_chain_omega(int n, const PhysicalScales& scales) {
  return 0.5 * bessel_zero_j0(n) * std::sqrt(scales.gravity / scales.length);
}

int modes_below(double alpha) {
  // j0n ~ pi (n - 1/4): start from that estimate and correct by the exact zeros.
  int n = std::max(0, static_cast<int>(2.0 * std::sqrt(std::max(alpha, 0.0)) / M_PI + 0.25) - 1);
  while (n > 0 && critical_alpha(n) >= alpha) --n;
  while (critical_alpha(n + 1) < alpha) ++n;
  return n;
}

std::vector<CriticalValue> critical_table(int modes, const PhysicalScales& scales) {
  std::vector<CriticalValue> table;
  for (int n = 1; n <= modes; ++n) {
    table.push_back({n, bessel_zero_j0(n), critical_alpha(n), hanging_chain_omega(n, scales)});
  }
  return table;
}

double LinearModeShape::radius(double s) const {
  return gsl_sf_bessel_J0(2.0 * std::sqrt(alpha * (1.0 - s)));
}

double LinearModeShape::slope(double s) const {
  // tau0 = alpha * y_free.
  return alpha * linear_slope_ratio(alpha, 1.0 - s);
}

double linear_slope_ratio(double alpha, double z) {
  const double x = 2.0 * std::sqrt(alpha * z);
  return x < 1e-8 ? 1.0 - x * x / 8.0 : 2.0 * gsl_sf_bessel_J1(x) / x;
}

ValueWithError linear_top_residual(double alpha) {
  const double x = 2.0 * std::sqrt(alpha);
  gsl_sf_result j0;
  gsl_sf_bessel_J0_e(x, &j0);
  // alpha is known to half an ulp, so x to a quarter of its own ulp; J0' = -J1.
  const double rounding = 0.5 * std::numeric_limits<double>::epsilon() * x * std::abs(gsl_sf_bessel_J1(x));
  return {j0.val, j0.err + rounding};
}

LinearModeShape linear_mode(int n) { return {n, critical_alpha(n)}; }

}  // namespace helicoseir::linear
