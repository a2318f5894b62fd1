#include <gtest/gtest.h>

#include <cmath>

#include "shooting/FreeEndSeries.hpp"

namespace helicoseir::shooting {
namespace {

double f(double tau) { return tau / std::sqrt(1 + tau * tau); }

TEST(FreeEndSeries, FirstCoefficientsFollowTheRecurrence) {
  const double tau0 = 0.7, alpha = 12.0;
  const FreeEndSeries series(tau0, alpha, 12);
  const auto& a = series.coefficients();
  EXPECT_DOUBLE_EQ(a[0].value(), tau0);
  EXPECT_NEAR(a[1].value(), -alpha * f(tau0) / 2.0, 1e-15);
  // a2 = -alpha f'(tau0) a1 / 6
  const double df = std::pow(1 + tau0 * tau0, -1.5);
  EXPECT_NEAR(a[2].value(), -alpha * df * a[1].value() / 6.0, 1e-14);
}

TEST(FreeEndSeries, SatisfiesTheConfigurationEquationNearTheFreeEnd) {
  for (const double tau0 : {0.01, 1.0, 30.0}) {
    const double alpha = 40.0;
    const FreeEndSeries series(tau0, alpha, 16);
    const double z = 1e-3;
    const double h = 1e-6;
    const SeriesStart m = series.at(z - h), c = series.at(z), p = series.at(z + h);
    const double second = (p.slope.value() - m.slope.value()) / (2 * h);
    const double residual = z * second + 2 * c.slope.value() + alpha * f(c.tau.value());
    EXPECT_NEAR(residual, 0.0, 1e-7 * alpha * std::abs(f(tau0))) << "tau0 = " << tau0;
  }
}

TEST(FreeEndSeries, DerivativesMatchFiniteDifferences) {
  const double tau0 = 2.0, alpha = 20.0, z = 2e-3, h = 1e-6;
  const SeriesStart c = FreeEndSeries(tau0, alpha, 14).at(z);
  const double dtau0 = (FreeEndSeries(tau0 + h, alpha, 14).at(z).tau.value() -
                        FreeEndSeries(tau0 - h, alpha, 14).at(z).tau.value()) / (2 * h);
  const double dalpha = (FreeEndSeries(tau0, alpha + h, 14).at(z).tau.value() -
                         FreeEndSeries(tau0, alpha - h, 14).at(z).tau.value()) / (2 * h);
  EXPECT_NEAR(c.tau.derivatives()[0], dtau0, 1e-8);
  EXPECT_NEAR(c.tau.derivatives()[1], dalpha, 1e-8);
}

TEST(FreeEndSeries, DepthIsTheIntegralOfCosPhi) {
  // Simpson's rule on cos(phi) = 1 / sqrt(1 + tau^2) from the series' own tau, against the depth series.
  const double tau0 = 3.0, alpha = 5.0, z = 2e-2;
  const FreeEndSeries series(tau0, alpha, 16);
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double tau = series.at(z * i / n).tau.value();
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) / std::sqrt(1 + tau * tau);
  }
  EXPECT_NEAR(series.at(z).depth, sum * z / (3 * n), 1e-14);
}

}  // namespace
}  // namespace helicoseir::shooting
