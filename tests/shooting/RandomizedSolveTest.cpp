// Property test over random valid inputs: for modes 1-8 and alpha in (alpha_n, 1e4], solve either returns
// the requested mode with y_free right to 1e-10 against an independent value, or refuses with a
// ConvergenceError, and refuses only where the amplitude cannot be determined to that accuracy (within
// about 1e-5 of alpha_n, where it inherits the rounding of alpha). The independent values: long-double
// direct shooting within 1e-2 of alpha_n, a second solve with a tighter tolerance, a longer series and
// another start point elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/LongDoubleShooting.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {
namespace {

double draw_distance(std::mt19937_64& rng, double critical) {
  // Half the draws crowd the branch point (relative distance 1e-10 .. 1), half spread log-uniformly to 1e4.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) < 0.5) return std::pow(10.0, -10.0 + 10.0 * u(rng));
  return std::exp((std::log(1e4) - std::log(critical)) * u(rng)) - 1.0;
}

double independent_y_free(double alpha, double distance, double tau0_guess) {
  if (distance < 1e-2) return double(testing::long_double_root(alpha, tau0_guess) / alpha);
  ShootingOptions other;
  other.relative_tolerance = 1e-14;
  other.series_order = 22;
  other.series_start = 3e-2;
  return ShootingSolver(other).refine(alpha, tau0_guess).y_free;
}

TEST(RandomizedSolve, RightAmplitudeOrARefusalWhereItCannotBeDetermined) {
  std::mt19937_64 rng(20261215);
  const ShootingSolver solver;
  int converged = 0;
  for (int trial = 0; trial < 48; ++trial) {
    const int mode = 1 + trial % 8;
    const double critical = linear::critical_alpha(mode);
    const double distance = draw_distance(rng, critical);
    const double alpha = critical * (1.0 + distance);
    try {
      const Equilibrium e = solver.solve(alpha, mode);
      ++converged;
      ASSERT_EQ(e.mode, mode) << "alpha " << alpha;
      const double reference = independent_y_free(alpha, distance, e.tau_free);
      EXPECT_NEAR(e.y_free, reference, 1e-10 * reference) << "mode " << mode << " distance " << distance;
    } catch (const ConvergenceError& e) {
      EXPECT_LT(distance, 1e-5) << "mode " << mode << " alpha " << alpha << ": " << e.what();
    }
  }
  EXPECT_GE(converged, 30);  // the draws below 1e-5 are about a quarter
}

}  // namespace
}  // namespace helicoseir::shooting
