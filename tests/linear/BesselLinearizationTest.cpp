#include <gsl/gsl_sf_bessel.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir::linear {
namespace {

// Zeros of J0 from Abramowitz & Stegun, Table 9.5 (independent of GSL's algorithm).
constexpr double kTabulatedJ0Zeros[] = {2.404825557695773, 5.520078110286311, 8.653727912911012,
                                        11.79153443901428, 14.93091770848779};

// The same zeros to 30 digits (mpmath's besseljzero, an arbitrary-precision computation independent of GSL),
// rounded to 17: the tool promises them to the rounding of a double.
constexpr double kExactJ0Zeros[] = {2.4048255576957728, 5.5200781102863106, 8.6537279129110122,
                                    11.791534439014282, 14.930917708487786};

TEST(BesselLinearization, ZerosAreCorrectlyRounded) {
  // GSL's own zeros are up to 6 ulps off (j02 = 5.5200781102863044); the polished ones within one ulp.
  for (int n = 1; n <= 5; ++n) {
    EXPECT_NEAR(bessel_zero_j0(n), kExactJ0Zeros[n - 1], 2.3e-16 * kExactJ0Zeros[n - 1]) << "n = " << n;
  }
}

TEST(BesselLinearization, ZerosMatchTabulatedValues) {
  for (int n = 1; n <= 5; ++n) {
    EXPECT_NEAR(bessel_zero_j0(n), kTabulatedJ0Zeros[n - 1], 1e-14 * kTabulatedJ0Zeros[n - 1]);
    EXPECT_NEAR(gsl_sf_bessel_J0(bessel_zero_j0(n)), 0.0, 1e-14);  // |J0'| < 1, j0n rounded to 1e-16 relative
  }
}

TEST(BesselLinearization, CriticalValuesAreQuarterSquares) {
  for (int n = 1; n <= 5; ++n) {
    const double j = kTabulatedJ0Zeros[n - 1];
    EXPECT_NEAR(critical_alpha(n), j * j / 4.0, 1e-13 * j * j);
  }
}

TEST(BesselLinearization, ZerosInterlaceWithMcMahonAsymptotics) {
  // McMahon: j0n = b + 1/(8b) - 31/(384 b^3) + ..., b = (n - 1/4) pi. Good to ~1e-9 at n = 50.
  for (int n = 20; n <= 200; n += 60) {
    const double b = (n - 0.25) * M_PI;
    EXPECT_NEAR(bessel_zero_j0(n), b + 1.0 / (8 * b) - 31.0 / (384 * b * b * b), 1e-9);
  }
}

TEST(BesselLinearization, HangingChainFrequenciesAreCriticalRotationRates) {
  // A chain rotating at its n-th natural frequency sits exactly at the n-th branch point.
  const PhysicalScales scales{2.5, 9.81};
  for (int n = 1; n <= 8; ++n) {
    const double omega = hanging_chain_omega(n, scales);
    EXPECT_NEAR(scales.alpha_from_omega(omega), critical_alpha(n), 1e-12 * critical_alpha(n));
  }
}

TEST(BesselLinearization, ModesBelowCountsCriticalValues) {
  EXPECT_EQ(modes_below(1.0), 0);
  EXPECT_EQ(modes_below(critical_alpha(1)), 0);
  EXPECT_EQ(modes_below(std::nextafter(critical_alpha(1), 10.0)), 1);
  for (int n = 1; n <= 60; n += 7) {
    EXPECT_EQ(modes_below(critical_alpha(n) * (1 + 1e-12)), n);
    EXPECT_EQ(modes_below(critical_alpha(n + 1)), n);
  }
}

TEST(BesselLinearization, LinearModeHasNMinusOneInteriorNodes) {
  for (int n = 1; n <= 6; ++n) {
    const LinearModeShape m = linear_mode(n);
    EXPECT_NEAR(m.radius(0.0), 0.0, 1e-14);
    EXPECT_DOUBLE_EQ(m.radius(1.0), 1.0);
    int changes = 0;
    for (int i = 1; i < 2000; ++i) {
      if ((m.radius(i / 2000.0) > 0) != (m.radius((i + 1) / 2000.0) > 0)) ++changes;
    }
    EXPECT_EQ(changes, n - 1) << "mode " << n;
  }
}

TEST(BesselLinearization, LinearSlopeSatisfiesFirstIntegralForm) {
  // (b) with l = 1: (1 - s) t' - t + alpha y = 0 for the linear mode, t' by central differences.
  const LinearModeShape m = linear_mode(3);
  for (double s = 0.05; s < 0.96; s += 0.1) {
    const double h = 1e-5;
    const double dt = (m.slope(s + h) - m.slope(s - h)) / (2 * h);
    EXPECT_NEAR((1 - s) * dt - m.slope(s) + m.alpha * m.radius(s), 0.0, 1e-6 * m.alpha);
  }
}

TEST(BesselLinearization, RejectsModeZero) { EXPECT_THROW(critical_alpha(0), InputError); }

}  // namespace
}  // namespace helicoseir::linear
