// Property test over random valid inputs (issue 7): for modes 1-8 and alpha in (alpha_n, 1e4], solve either
// returns the requested mode with finite values passing the integral-form check, or throws
// ConvergenceError; never a wrong mode, never a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/ShapeSpline.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {
namespace {

double draw_alpha(std::mt19937_64& rng, double critical) {
  // Half the draws crowd the branch point (relative distance 1e-10 .. 1), half spread log-uniformly to 1e4.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) < 0.5) return critical * (1.0 + std::pow(10.0, -10.0 + 10.0 * u(rng)));
  return std::exp(std::log(critical) + (std::log(1e4) - std::log(critical)) * u(rng));
}

TEST(RandomizedSolve, RightModeAndIntegralFormOrAConvergenceError) {
  std::mt19937_64 rng(20261212);
  const ShootingSolver solver;
  int converged = 0;
  for (int trial = 0; trial < 48; ++trial) {
    const int mode = 1 + trial % 8;
    const double alpha = draw_alpha(rng, linear::critical_alpha(mode));
    try {
      const Equilibrium e = solver.solve(alpha, mode, 2001);
      ++converged;
      ASSERT_EQ(e.mode, mode) << "alpha " << alpha;
      ASSERT_TRUE(std::isfinite(e.y_free) && std::isfinite(e.t_top) && std::isfinite(e.x_free)) << alpha;
      ASSERT_GT(e.y_free, 0.0);
      ASSERT_LT(e.y_free, 1.0);
      const testing::ShapeSpline y(e.shape, [](const ShapeSample& p) { return p.y; });
      for (int i = 1; i < 10; ++i) {
        const ShapeSample& p = e.shape[i * 200];
        EXPECT_NEAR((1 - p.s) * std::tan(p.phi), alpha * y.integral(p.s, 1.0), 1e-6 * alpha)
            << "mode " << mode << " alpha " << alpha << " s " << p.s;
      }
    } catch (const ConvergenceError& e) {
      EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(converged, 40);  // only draws within ~1e-10 of a branch point may fail
}

}  // namespace
}  // namespace helicoseir::shooting
