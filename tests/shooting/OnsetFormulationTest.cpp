// The onset formulation against two independent references: the direct shooting residual where its
// cancellation is mild, and a direct shooting in long double (LongDoubleShooting.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/OnsetFormulation.hpp"
#include "shooting/ShootingSolver.hpp"
#include "shooting/LongDoubleShooting.hpp"

namespace helicoseir::shooting {
namespace {

using testing::long_double_root;
using testing::Real;

TEST(OnsetFormulation, NonlinearPartMatchesTheDirectResidualWhereItsCancellationIsMild) {
  // (R / tau0 - J0(2 sqrt(alpha))) / s from the direct shooting loses about 1e-13 / s: compared at s >= 0.01.
  const ShootingSolver direct;
  for (const double alpha : {1.5, 8.0, 20.0, 60.0}) {
    for (const double s : {0.01, 0.1, 1.0, 10.0}) {
      const double tau0 = std::sqrt(s);
      const double from_direct = (direct.shoot(tau0, alpha).residual / tau0 - linear::linear_top_residual(alpha).value) / s;
      const double h = onset_nonlinear_part(alpha, s, 1e-13);
      EXPECT_NEAR(h, from_direct, 1e-11 / s * (1 + std::abs(h))) << "alpha " << alpha << " s " << s;
    }
  }
}

ShootingSolver solver_with_accuracy(double accuracy) {
  ShootingOptions options;
  options.accuracy = accuracy;
  return ShootingSolver(options);
}

TEST(OnsetFormulation, SolveNearEachBranchPointAgreesWithLongDoubleShooting) {
  // 1e-6 above alpha_n the error bound is 2e-10 to 4e-10 (see below): the solver is allowed that much, and
  // the answer is checked against 4e-10 there, against 1e-10 from 1e-5 on.
  const ShootingSolver solver = solver_with_accuracy(1e-9);
  for (int n = 1; n <= 3; ++n) {
    const double critical = linear::critical_alpha(n);
    for (const double distance : {1e-6, 1e-5, 1e-4, 9.99e-4, 1.01e-3}) {
      const double alpha = critical * (1 + distance);
      const Equilibrium e = solver.solve(alpha, n);
      const Real reference = long_double_root(alpha, e.tau_free) / alpha;
      EXPECT_EQ(e.mode, n);
      const double tolerance = distance < 1e-5 ? 4e-10 : 1e-10;
      EXPECT_NEAR(e.y_free, double(reference), tolerance * double(reference)) << "mode " << n << " distance " << distance;
    }
  }
}

TEST(OnsetFormulation, HighModesNearTheirBranchPoints) {
  // The hostile test's cases (1% to 8% wrong before): modes 10 and 20 at alpha_n + 1e-6, where the
  // relative distance is 4e-9 and 1e-9 and y_free is determined to about 1e-7, and at alpha_n (1 + 1e-5).
  const ShootingSolver solver = solver_with_accuracy(1e-6);
  for (const int n : {10, 20}) {
    const double critical = linear::critical_alpha(n);
    for (const auto& [alpha, tolerance] : {std::pair{critical + 1e-6, 1e-7}, {critical * (1 + 1e-5), 1e-10}}) {
      const Equilibrium e = solver.solve(alpha, n);
      const Real reference = long_double_root(alpha, e.tau_free) / alpha;
      EXPECT_EQ(e.mode, n);
      EXPECT_NEAR(e.y_free, double(reference), tolerance * double(reference)) << "mode " << n << " alpha " << alpha;
    }
  }
}

TEST(OnsetFormulation, ErrorBoundHoldsWhereTheAnswerIsConditionedByTheRoundingOfAlpha) {
  for (int n = 1; n <= 3; ++n) {
    for (const double distance : {1e-8, 1e-7, 1e-6}) {
      const double alpha = linear::critical_alpha(n) * (1 + distance);
      const OnsetRoot root = onset_root(alpha, 1e-13);
      const Real reference = long_double_root(alpha, root.tau0);
      EXPECT_LE(std::abs(root.tau0 - double(reference)), root.relative_error * double(reference))
          << "mode " << n << " distance " << distance;
      // The bound is not vacuous: it shrinks with the distance like 1 / distance.
      EXPECT_LT(root.relative_error, 1e-15 / distance) << "mode " << n << " distance " << distance;
    }
  }
}

TEST(OnsetFormulation, SolveRefusesAnAmplitudeBelowItsAccuracyAndGivesItOnRequest) {
  const double critical = linear::critical_alpha(2);
  const double alpha = critical * (1 + 1e-9);
  EXPECT_THROW(ShootingSolver().solve(alpha, 2), ConvergenceError);
  ShootingOptions loose;
  loose.accuracy = 1e-5;
  const Equilibrium e = ShootingSolver(loose).solve(alpha, 2);
  // The onset law y_free^2 / (alpha - alpha_n) -> const, linear in the distance: the long-double
  // reference 1e-6 above alpha_n fixes the constant to 1e-6 here.
  const double near = critical * (1 + 1e-6);
  const double y_near = double(long_double_root(near, solver_with_accuracy(1e-9).solve(near, 2).tau_free) / near);
  EXPECT_NEAR(e.y_free * e.y_free / (alpha - critical), y_near * y_near / (near - critical),
              2e-5 * y_near * y_near / (near - critical));
}

}  // namespace
}  // namespace helicoseir::shooting
