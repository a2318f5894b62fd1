// Checks of returned equilibria against forms of the equation the solver never integrates: the integral
// form (a), the first integral (b), the geometry x' = cos(phi), y' = sin(phi), the force balance along the
// chain, self-similarity and the Bessel limit. Derivatives and integrals come from splines of the samples.
#include <gsl/gsl_sf_bessel.h>
#include <gtest/gtest.h>

#include <cmath>

#include "linear/BesselLinearization.hpp"
#include "shooting/ShapeSpline.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {
namespace {
using testing::ShapeSpline;

struct Case {
  double alpha;
  int mode;
};
const Case kCases[] = {{2.0, 1}, {14.7, 2}, {40.8, 3}, {60.0, 5}, {100.0, 4}, {200.0, 5}, {200.0, 1}};

constexpr int kSamples = 4001;

TEST(EquilibriumChecks, IntegralFormA) {
  // (1 - s) t(s) = alpha * integral_s^1 y: the moment balance the paper starts from (eq. 4 to 9).
  for (const Case c : kCases) {
    const Equilibrium e = ShootingSolver().solve(c.alpha, c.mode, kSamples);
    const ShapeSpline y(e.shape, [](const ShapeSample& p) { return p.y; });
    for (int i = 1; i < 20; ++i) {
      const ShapeSample& p = e.shape[i * (kSamples - 1) / 20];
      const double lhs = (1 - p.s) * std::tan(p.phi);
      const double rhs = c.alpha * y.integral(p.s, 1.0);
      EXPECT_NEAR(lhs, rhs, 1e-9 * c.alpha) << "alpha " << c.alpha << " mode " << c.mode << " s " << p.s;
    }
  }
}

TEST(EquilibriumChecks, FirstIntegralFormB) {
  // (1 - s) t' - t + alpha y = 0 (paper eq. 9), t' from the spline of t = tan(phi).
  for (const Case c : kCases) {
    const Equilibrium e = ShootingSolver().solve(c.alpha, c.mode, kSamples);
    const ShapeSpline t(e.shape, [](const ShapeSample& p) { return std::tan(p.phi); });
    for (int i = 1; i < 20; ++i) {
      const ShapeSample& p = e.shape[i * (kSamples - 1) / 20];
      const double residual = (1 - p.s) * t.derivative(p.s) - std::tan(p.phi) + c.alpha * p.y;
      EXPECT_NEAR(residual, 0.0, 1e-6 * c.alpha) << "alpha " << c.alpha << " mode " << c.mode << " s " << p.s;
    }
  }
}

TEST(EquilibriumChecks, GeometryAndTopBoundary) {
  for (const Case c : kCases) {
    const Equilibrium e = ShootingSolver().solve(c.alpha, c.mode, kSamples);
    const ShapeSpline x(e.shape, [](const ShapeSample& p) { return p.x; });
    const ShapeSpline y(e.shape, [](const ShapeSample& p) { return p.y; });
    EXPECT_NEAR(e.shape.front().x, 0.0, 1e-15);
    EXPECT_NEAR(e.shape.front().y, 0.0, 1e-11);
    EXPECT_NEAR(e.shape.back().y, e.y_free, 1e-15);
    EXPECT_NEAR(e.shape.back().x, e.x_free, 1e-15);
    for (int i = 1; i < 20; ++i) {
      const ShapeSample& p = e.shape[i * (kSamples - 1) / 20];
      EXPECT_NEAR(x.derivative(p.s), std::cos(p.phi), 1e-7);
      EXPECT_NEAR(y.derivative(p.s), std::sin(p.phi), 1e-7);
    }
  }
}

TEST(EquilibriumChecks, TensionBalancesWeightAndCentrifugalForce) {
  // T cos(phi) = weight below (1 - s); T sin(phi) = alpha * integral_s^1 y; at the top T^2 = 1 + (alpha int y)^2.
  for (const Case c : kCases) {
    const Equilibrium e = ShootingSolver().solve(c.alpha, c.mode, kSamples);
    const ShapeSpline y(e.shape, [](const ShapeSample& p) { return p.y; });
    const double horizontal = c.alpha * y.integral(0.0, 1.0);
    EXPECT_NEAR(e.top_tension, std::hypot(1.0, horizontal), 1e-9 * e.top_tension);
    EXPECT_NEAR(e.t_top, horizontal, 1e-9 * (1 + std::abs(horizontal)));
  }
}

// Nodes of y (zeros on the open interval), found from the spline, as distances z = 1 - s from the free end.
std::vector<double> nodes_from_free_end(const Equilibrium& e) {
  const ShapeSpline y(e.shape, [](const ShapeSample& p) { return p.y; });
  std::vector<double> z;
  for (std::size_t i = e.shape.size() - 1; i > 1; --i) {
    double a = e.shape[i - 1].s, b = e.shape[i].s;
    if ((y(a) > 0) == (y(b) > 0)) continue;
    for (int it = 0; it < 80; ++it) {
      const double m = 0.5 * (a + b);
      ((y(m) > 0) == (y(a) > 0) ? a : b) = m;
    }
    z.push_back(1.0 - 0.5 * (a + b));
  }
  return z;
}

TEST(EquilibriumChecks, PartBelowTheKthNodeIsAModeKHelicoseir) {
  // Same omega, shorter chain: alpha' = alpha * (part length), and the same free-end slope.
  const ShootingSolver solver;
  for (const Case c : {Case{40.8, 3}, Case{100.0, 5}, Case{200.0, 4}}) {
    const Equilibrium e = solver.solve(c.alpha, c.mode, kSamples);
    const std::vector<double> z = nodes_from_free_end(e);
    ASSERT_EQ(static_cast<int>(z.size()), c.mode - 1);
    for (int k = 1; k < c.mode; ++k) {
      const Equilibrium part = solver.solve(c.alpha * z[k - 1], k);
      EXPECT_NEAR(part.tau_free, e.tau_free, 1e-8 * e.tau_free) << "alpha " << c.alpha << " k " << k;
    }
  }
}

TEST(EquilibriumChecks, SmallAmplitudeShapeTendsToTheBesselMode) {
  // Just above alpha_n the normalised shape approaches J0(2 sqrt(alpha_n (1 - s))); the deviation is of
  // the order of the distance to the branch point.
  const ShootingSolver solver;
  for (int n = 1; n <= 4; ++n) {
    const linear::LinearModeShape bessel = linear::linear_mode(n);
    double deviation[2];
    for (int j = 0; j < 2; ++j) {
      const double epsilon = j == 0 ? 1e-4 : 1e-5;
      const Equilibrium e = solver.solve(bessel.alpha * (1 + epsilon), n, 401);
      deviation[j] = 0.0;
      for (const ShapeSample& p : e.shape) {
        deviation[j] = std::max(deviation[j], std::abs(p.y / e.y_free - bessel.radius(p.s)));
      }
    }
    EXPECT_LT(deviation[1], 1e-3) << "mode " << n;
    EXPECT_NEAR(deviation[0] / deviation[1], 10.0, 2.0) << "mode " << n;
  }
}

}  // namespace
}  // namespace helicoseir::shooting
