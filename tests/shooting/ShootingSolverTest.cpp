#include <gtest/gtest.h>

#include <cmath>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {
namespace {

TEST(ShootingSolver, LinearizedResidualOnTheVerticalChainIsTheBesselFunction) {
  // dR/dtau0 at tau0 = 0 comes from the variational equations started by the series; the linear theory
  // gives it in closed form, J0(2 sqrt(alpha)) (GSL).
  const ShootingSolver solver;
  for (const double alpha : {0.3, 1.4, 10.0, 40.8, 200.0, 1e3}) {
    const double bessel = linear::linear_top_residual(alpha).value;
    EXPECT_NEAR(solver.shoot(0.0, alpha).d_tau0, bessel, 1e-11) << "alpha " << alpha;
  }
}

TEST(ShootingSolver, ResidualIsOddInTheFreeEndSlope) {
  const ShootingSolver solver;
  for (const double tau0 : {1e-6, 0.3, 5.0, 80.0}) {
    const Shot plus = solver.shoot(tau0, 40.8), minus = solver.shoot(-tau0, 40.8);
    EXPECT_NEAR(plus.residual, -minus.residual, 1e-13 * (std::abs(plus.residual) + tau0));
    EXPECT_NEAR(plus.d_tau0, minus.d_tau0, 1e-12 * std::abs(plus.d_tau0));
    EXPECT_EQ(plus.interior_sign_changes, minus.interior_sign_changes);
  }
}

TEST(ShootingSolver, VariationalDerivativesMatchFiniteDifferences) {
  const ShootingSolver solver;
  for (const auto& [tau0, alpha] : {std::pair{0.5, 3.0}, {4.0, 14.7}, {30.0, 40.8}, {1e-4, 20.0}}) {
    const Shot shot = solver.shoot(tau0, alpha);
    const double h0 = 1e-5 * std::max(tau0, 1e-3), ha = 1e-5 * alpha;
    const double fd_tau0 = (solver.shoot(tau0 + h0, alpha).residual - solver.shoot(tau0 - h0, alpha).residual) / (2 * h0);
    const double fd_alpha = (solver.shoot(tau0, alpha + ha).residual - solver.shoot(tau0, alpha - ha).residual) / (2 * ha);
    EXPECT_NEAR(shot.d_tau0, fd_tau0, 1e-6 * (std::abs(fd_tau0) + 1)) << tau0 << " " << alpha;
    EXPECT_NEAR(shot.d_alpha, fd_alpha, 1e-6 * (std::abs(fd_alpha) + tau0 / alpha)) << tau0 << " " << alpha;
  }
}

TEST(ShootingSolver, LinearTestFunctionVanishesAtTheBesselValues) {
  // On the vertical state dR/dtau0 is the linearized residual, proportional to J0(2 sqrt(alpha)).
  const ShootingSolver solver;
  for (int n = 1; n <= 5; ++n) {
    const double a = linear::critical_alpha(n);
    const double below = solver.shoot(0.0, a * (1 - 1e-9)).d_tau0;
    const double above = solver.shoot(0.0, a * (1 + 1e-9)).d_tau0;
    EXPECT_LT(below * above, 0.0) << "mode " << n;
  }
}

TEST(ShootingSolver, ModeDoesNotExistAtOrBelowItsCriticalValue) {
  const ShootingSolver solver;
  try {
    solver.solve(linear::critical_alpha(3), 3);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("18.7217516976"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solver.solve(-1.0, 1), InputError);
  EXPECT_THROW(solver.solve(10.0, 0), InputError);
}

TEST(ShootingSolver, SolutionsAreReportedWithPositiveFreeEndRadius) {
  const ShootingSolver solver;
  for (int n = 1; n <= 3; ++n) {
    const Equilibrium e = solver.solve(40.8, n);
    EXPECT_GT(e.y_free, 0.0);
    EXPECT_EQ(e.mode, n);
  }
}

TEST(ShootingSolver, SolveReportsTheIterationsOfItsRootFinder) {
  const ShootingSolver solver;
  // Away from alpha_n: bisection to a 5% bracket, then Newton, quadratic from there: a few steps, never 0.
  const Equilibrium bracketed = solver.solve(14.7, 2);
  EXPECT_GE(bracketed.newton_iterations, 2);
  EXPECT_LE(bracketed.newton_iterations, 20);
  // Within 1e-3 of alpha_1: the onset formulation's TOMS 748 steps, at most its cap of 60.
  const Equilibrium onset = solver.solve(linear::critical_alpha(1) * (1.0 + 1e-4), 1);
  EXPECT_GE(onset.newton_iterations, 1);
  EXPECT_LE(onset.newton_iterations, 60);
  // Newton started at the converged slope stops after its first step, which is below the rounding floor.
  EXPECT_EQ(solver.refine(14.7, bracketed.tau_free).newton_iterations, 1);
}

TEST(ShootingSolver, IndependentOfToleranceSeriesOrderAndStartPoint) {
  // The accuracy target: y_free, t_top, phi_top_deg to 1e-10 relative.
  const ShootingSolver reference;
  ShootingOptions tight;
  tight.relative_tolerance = 1e-14;
  ShootingOptions other_start;
  other_start.series_order = 22;
  other_start.series_start = 3e-2;
  ShootingOptions short_series;
  short_series.series_order = 9;
  short_series.series_start = 2e-3;
  for (const auto& [alpha, mode] : {std::pair{2.0, 1}, {14.7, 2}, {40.8, 3}, {100.0, 4}, {200.0, 5}, {200.0, 1}}) {
    const Equilibrium e = reference.solve(alpha, mode);
    for (const ShootingOptions& o : {tight, other_start, short_series}) {
      const Equilibrium r = ShootingSolver(o).refine(alpha, e.tau_free);
      EXPECT_NEAR(r.y_free, e.y_free, 1e-11 * std::abs(e.y_free)) << alpha << " mode " << mode;
      EXPECT_NEAR(r.t_top, e.t_top, 1e-11 * std::abs(e.t_top)) << alpha << " mode " << mode;
      EXPECT_NEAR(r.phi_top_deg, e.phi_top_deg, 1e-11 * std::abs(e.phi_top_deg)) << alpha << " mode " << mode;
      EXPECT_NEAR(r.x_free, e.x_free, 1e-11 * e.x_free) << alpha << " mode " << mode;
    }
  }
}

TEST(ShootingSolver, KolodnerCountOfEquilibria) {
  // For alpha in (alpha_n, alpha_{n+1}] there are exactly n non-trivial equilibria up to mirror symmetry.
  // Counted here by an independent sign scan of R / tau0 (the solver counts nodes instead).
  const ShootingSolver solver;
  for (const double alpha : {1.5, 7.0, 7.7, 18.7, 30.0, 50.0, linear::critical_alpha(4)}) {
    const int n = linear::modes_below(alpha);
    int changes = 0;
    double previous = solver.shoot(1e-9 * alpha, alpha).residual;
    for (int i = 1; i <= 1200; ++i) {
      const double y = std::pow(double(i) / 1200, 2.0) * (1 - 1e-9);
      const double r = solver.shoot(alpha * y, alpha).residual;
      if ((r > 0) != (previous > 0)) ++changes;
      previous = r;
    }
    EXPECT_EQ(changes, n) << "alpha = " << alpha;
    const std::vector<Equilibrium> all = solver.all_equilibria(alpha);
    ASSERT_EQ(static_cast<int>(all.size()), n) << "alpha = " << alpha;
    std::vector<int> modes;
    for (const auto& e : all) modes.push_back(e.mode);
    std::sort(modes.begin(), modes.end());
    for (int k = 0; k < n; ++k) EXPECT_EQ(modes[k], k + 1) << "alpha = " << alpha;
  }
}

TEST(ShootingSolver, WorksToVeryLargeAlpha) {
  const ShootingSolver solver;
  for (const auto& [alpha, mode] : {std::pair{1e4, 1}, {1e4, 8}, {3000.0, 5}}) {
    const Equilibrium e = solver.solve(alpha, mode);
    EXPECT_EQ(e.mode, mode);
    EXPECT_GT(e.y_free, 0.0);
    EXPECT_LT(e.y_free, 1.0);
    EXPECT_LT(std::abs(e.residual), 1e-9 * alpha);
  }
}

}  // namespace
}  // namespace helicoseir::shooting
