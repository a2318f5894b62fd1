// The pitchfork coefficients against two independent routes: the onset formulation's integration of the
// nonlinear part (an ODE, where the coefficient is a quadrature), and fits of solve()'s own amplitudes
// between 1e-5 and 1e-3 above alpha_n (solve is accurate to 1e-10 there).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "linear/BesselLinearization.hpp"
#include "shooting/NormalForm.hpp"
#include "shooting/OnsetFormulation.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {
namespace {

TEST(NormalForm, QuadratureMatchesTheOnsetIntegration) {
  for (int n = 1; n <= 20; ++n) {
    const PitchforkCoefficients c = pitchfork_coefficients(n);
    const double integrated = onset_nonlinear_part(linear::critical_alpha(n), 0.0, 1e-13);
    EXPECT_NEAR(c.nonlinear_part, integrated, 1e-10 * std::abs(integrated)) << "mode " << n;
  }
}

// y_free^2 / (alpha - alpha_n) = c^2 (1 + 2 d delta + O(delta^2)): a cubic fit in delta over 1e-5 to 4e-4
// (relative) above alpha_n. A quadratic fit up to 1e-3 is biased by the truncation by 3e-5 in d_n for mode 5.
TEST(NormalForm, OnsetLawMatchesFitsOfTheSolvedAmplitudes) {
  const ShootingSolver solver;
  for (int n = 1; n <= 5; ++n) {
    const double critical = linear::critical_alpha(n);
    const double distances[] = {1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 3e-4, 4e-4};
    Eigen::MatrixXd basis(7, 4);
    Eigen::VectorXd ratio(7);
    for (int i = 0; i < 7; ++i) {
      const double delta = critical * distances[i];
      const Equilibrium e = solver.solve(critical + delta, n);
      basis.row(i) << 1.0, delta, delta * delta, delta * delta * delta;
      ratio[i] = e.y_free * e.y_free / delta;
    }
    const Eigen::Vector4d fit = basis.colPivHouseholderQr().solve(ratio);
    const double c = std::sqrt(fit[0]), d = fit[1] / (2.0 * fit[0]);
    const PitchforkCoefficients law = pitchfork_coefficients(n);
    EXPECT_NEAR(law.onset_coefficient, c, 1e-8 * c) << "mode " << n;
    EXPECT_NEAR(law.onset_correction, d, 1e-5 * std::abs(d)) << "mode " << n;
    EXPECT_NEAR(law.a2, 1.0 / (critical * critical * c * c), 1e-8 * law.a2) << "mode " << n;
  }
}

}  // namespace
}  // namespace helicoseir::shooting
