// The gyroscopic spectrum of the chain in space (issue 12): the vertical state's rotating-frame
// frequencies, the stiffness counts of the modes, Kelvin-Tait-Chetaev with and without the Coriolis force,
// the planar spectrum inside the in-plane block, and the projection against the full problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include "ancf/EquilibriumStability.hpp"
#include "gyroscopic/GyroscopicSpectrum.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::gyroscopic {
namespace {

using Complex = std::complex<double>;

struct State {
  ancf::CableModel<3> model;
  Eigen::VectorXd q;
};

State branch_state(double alpha, int mode, int elements, double axial_stiffness = 1e6) {
  ancf::AnalysisOptions options;
  options.elements = elements;
  options.axial_stiffness = axial_stiffness;
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, mode);
  ancf::CableModel<3> model = ancf::make_model<3>(e.alpha, options);
  Eigen::VectorXd q = ancf::analyze_equilibrium(model, e, options).q;
  return {std::move(model), std::move(q)};
}

State vertical_state(double alpha, int elements) {
  ancf::AnalysisOptions options;
  options.elements = elements;
  ancf::CableModel<3> model = ancf::make_model<3>(alpha, options);
  Eigen::VectorXd q = ancf::analyze_vertical(model, options).q;
  return {std::move(model), std::move(q)};
}

GyroscopicSpectrum spectrum(const State& s, GyroscopicOptions options = {}) {
  GyroscopicSpectrum r = gyroscopic_spectrum(s.model, s.q, options);
  EXPECT_TRUE(r.converged()) << r.detail;
  return r;
}

double nearest_frequency_error(const GyroscopicSpectrum& s, double frequency) {
  double error = INFINITY;
  for (Complex l : s.eigenvalues) error = std::min(error, std::abs(l.imag() - frequency));
  return error;
}

// The largest error of the rotating-frame frequencies |W_k - omega| and W_k + omega, k = 1..4.
double vertical_frequency_error(double alpha, int elements) {
  GyroscopicOptions options;
  options.eigenvalues = 20;
  const GyroscopicSpectrum s = spectrum(vertical_state(alpha, elements), options);
  EXPECT_FALSE(s.symmetry_removed);  // the rotation maps the vertical state to itself
  for (Complex l : s.eigenvalues) EXPECT_LE(std::abs(l.real()), 1e-10 * std::abs(l)) << l;
  EXPECT_EQ(s.verdict, Verdict::Stable);
  EXPECT_EQ(s.max_real_part, 0.0);
  const double omega = std::sqrt(alpha);
  double worst = 0.0;
  for (int k = 1; k <= 4; ++k) {
    const double w = linear::bessel_zero_j0(k) / 2.0;
    worst = std::max({worst, nearest_frequency_error(s, std::abs(w - omega)), nearest_frequency_error(s, w + omega)});
  }
  return worst;
}

// Below alpha_1 every eigenvalue is on the axis (exactly, after the symmetrization), at the continuum's
// frequencies to the mesh's accuracy, which improves as elements are added: measured 3.1e-5 on 16 elements
// and 1.0e-6 on 32 (about h^5, the consistent-mass Ritz values converging from above).
TEST(GyroscopicSpectrum, VerticalStateOscillatesAtTheRotatingFrameFrequencies) {
  for (double alpha : {0.5, 1.2}) {
    const double coarse = vertical_frequency_error(alpha, 16);
    const double fine = vertical_frequency_error(alpha, 32);
    RecordProperty("error_16_alpha_" + std::to_string(alpha), std::to_string(coarse));
    RecordProperty("error_32_alpha_" + std::to_string(alpha), std::to_string(fine));
    EXPECT_LT(coarse, 5e-5) << alpha;
    EXPECT_LT(fine, 2e-6) << alpha;
    EXPECT_LT(fine, coarse / 8.0) << alpha;
  }
}

// Mode n has n - 1 unstable stiffness directions in its plane and n - 1 out of it (Sturm-Liouville).
TEST(GyroscopicSpectrum, ModeNHasNMinusOneNegativeDirectionsInAndOutOfPlane) {
  const shooting::ContinuumReference continuum;
  for (int n = 1; n <= 5; ++n) {
    const GyroscopicSpectrum s = spectrum(branch_state(1.3 * continuum.critical_alpha(n), n, 64));
    EXPECT_EQ(s.negative_in_plane, n - 1) << n;
    EXPECT_EQ(s.negative_out_of_plane, n - 1) << n;
    EXPECT_TRUE(s.symmetry_removed);
    EXPECT_LT(s.symmetry_residual, 1e-4) << n;
  }
}

// Kelvin-Tait-Chetaev: without G every negative direction is a real unstable eigenvalue; with damping
// relative to the rotating frame, G or not, the count with positive real part is the negative count.
TEST(GyroscopicSpectrum, UnstableCountIsTheNegativeStiffnessCountWithoutGOrWithDamping) {
  for (auto [alpha, mode] : {std::pair{14.6789, 2}, std::pair{20.0, 2}, std::pair{40.7747, 3}, std::pair{60.0, 3}}) {
    const State state = branch_state(alpha, mode, 64);
    GyroscopicOptions without_g;
    without_g.coriolis = false;
    const GyroscopicSpectrum plain = spectrum(state, without_g);
    EXPECT_EQ(plain.negative_stiffness(), 2 * (mode - 1)) << alpha;
    EXPECT_EQ(plain.unstable_count, plain.negative_stiffness()) << alpha;
    EXPECT_EQ(plain.verdict, Verdict::Divergence) << alpha;
    for (bool coriolis : {true, false}) {
      GyroscopicOptions damped;
      damped.coriolis = coriolis;
      damped.damping = 0.5;
      const GyroscopicSpectrum d = spectrum(state, damped);
      EXPECT_EQ(d.unstable_count, d.negative_stiffness()) << alpha << " coriolis " << coriolis;
      EXPECT_GT(d.max_real_part, 0.0) << alpha;
    }
  }
}

// Mode 1 has no negative stiffness: stable with or without damping, every Krein signature positive.
TEST(GyroscopicSpectrum, ModeOneIsStableWithAndWithoutDamping) {
  for (double alpha : {2.0, 5.0, 15.0, 40.0}) {
    const State state = branch_state(alpha, 1, 64);
    const GyroscopicSpectrum s = spectrum(state);
    EXPECT_EQ(s.verdict, Verdict::Stable) << alpha;
    EXPECT_EQ(s.max_real_part, 0.0) << alpha;
    EXPECT_EQ(s.negative_stiffness(), 0) << alpha;
    for (std::size_t k = 0; k < s.eigenvalues.size(); ++k) {
      EXPECT_EQ(s.eigenvalues[k].real(), 0.0) << alpha;
      EXPECT_EQ(s.krein[k], 1) << alpha << " " << s.eigenvalues[k];
    }
    GyroscopicOptions damped;
    damped.damping = 0.5;
    const GyroscopicSpectrum d = spectrum(state, damped);
    EXPECT_EQ(d.verdict, Verdict::Stable) << alpha;
    EXPECT_LT(d.max_real_part, 0.0) << alpha;  // the symmetry's eigenvalue 0 is removed, not just small
    EXPECT_EQ(d.unstable_count, 0) << alpha;
  }
}

// The in-plane block is the planar model: its lowest stiffness eigenvalues are the planar analysis's.
TEST(GyroscopicSpectrum, InPlaneBlockRecoversThePlanarSpectrum) {
  for (auto [alpha, mode] : {std::pair{14.6789, 2}, std::pair{40.7747, 3}}) {
    ancf::AnalysisOptions options;
    options.stability.tolerance = 1e-13;
    const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, mode);
    const std::vector<double> planar = ancf::analyze_equilibrium<2>(e, options).modal.eigenvalues;
    GyroscopicOptions tight;
    tight.eigen_solver.tolerance = 1e-13;
    const GyroscopicSpectrum s = spectrum(branch_state(alpha, mode, options.elements), tight);
    ASSERT_GE(s.in_plane_stiffness.size(), planar.size());
    for (std::size_t k = 0; k < planar.size(); ++k) {
      EXPECT_NEAR(s.in_plane_stiffness[k], planar[k], 1e-8 * std::abs(planar[k])) << alpha << " " << k;
    }
  }
}

// The largest relative error of the 12 listed eigenvalues of the projection against every mode.
double projection_error(const State& state, std::vector<int>* krein_mismatches = nullptr) {
  GyroscopicOptions dense;
  dense.method = Method::Dense;
  const GyroscopicSpectrum full = spectrum(state, dense);
  const GyroscopicSpectrum projected = spectrum(state);
  EXPECT_LT(projected.basis_size, full.basis_size);
  EXPECT_EQ(projected.verdict, full.verdict);
  double worst = 0.0;
  for (std::size_t k = 0; k < 12; ++k) {
    worst = std::max(worst, std::abs(projected.eigenvalues[k] - full.eigenvalues[k]) / std::abs(full.eigenvalues[k]));
    if (krein_mismatches && projected.krein[k] != full.krein[k]) krein_mismatches->push_back(static_cast<int>(k));
  }
  return worst;
}

// The projection (16 stiffness modes per block and the static corrections) against every mode: within
// 1e-7 relative on 12 and 24 elements (measured at most 9.8e-10; 9.9e-7 without the static response to G g_hat, below), with the same Krein signs and verdict.
TEST(GyroscopicSpectrum, ProjectionAgreesWithTheFullProblem) {
  double worst = 0.0;
  for (int elements : {12, 24}) {
    for (auto [alpha, mode] : {std::pair{5.0, 1}, std::pair{14.6789, 2}, std::pair{20.0, 2}}) {
      std::vector<int> mismatches;
      const double error = projection_error(branch_state(alpha, mode, elements), &mismatches);
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-7) << elements << " elements, alpha " << alpha;
      EXPECT_TRUE(mismatches.empty()) << elements << " elements, alpha " << alpha;
    }
  }
  RecordProperty("worst", std::to_string(worst));
  std::printf("projection against the full problem: worst %.3e\n", worst);
}

// The amended stiffness takes the Coriolis force of the rotation, G g_hat, through h = W^T G g_hat
// (ReducedSystem.hpp); its stiff (axial) part lies outside the modes and is the static correction's job
// like the other Coriolis forces. Without that response the projection erred by lambda^2 / EA (6.5e-7 at
// EA = 1e6, 5.7e-5 at 1e4 on 24 elements, which looked like the dynamic part of the axial modes); with it
// the error is round-off at every axial stiffness (measured 1.1e-9, 5.8e-10, 8.1e-9 at EA = 1e4, 1e6, 1e7).
TEST(GyroscopicSpectrum, ProjectionKeepsTheResponseToTheRotationsCoriolisForce) {
  for (double axial_stiffness : {1e4, 1e6, 1e7}) {
    const double error = projection_error(branch_state(20.0, 2, 24, axial_stiffness));
    std::printf("EA %.0e: projection error %.3e\n", axial_stiffness, error);
    EXPECT_LT(error, 1e-7) << "EA = " << axial_stiffness;
  }
}

// The verdict's edge where a window opens, by bisection on the same statics with either spectrum: the
// projection's edge is the full problem's (mode 2's first window on 24 elements; measured 7e-9 apart,
// 2.6e-5 before the rotation's Coriolis force had its static response).
double window_start(int elements, Method method) {
  GyroscopicOptions options;
  options.method = method;
  const auto flutters = [&](double alpha) { return spectrum(branch_state(alpha, 2, elements), options).verdict == Verdict::Flutter; };
  double stable = 19.385, unstable = 19.392;
  EXPECT_FALSE(flutters(stable));
  EXPECT_TRUE(flutters(unstable));
  while (unstable - stable > 1e-8) {
    const double mid = 0.5 * (stable + unstable);
    (flutters(mid) ? unstable : stable) = mid;
  }
  return 0.5 * (stable + unstable);
}

TEST(GyroscopicSpectrum, ProjectionPutsTheWindowEdgeWhereTheFullProblemDoes) {
  const double projected = window_start(24, Method::Projection), full = window_start(24, Method::Dense);
  std::printf("mode 2 window start on 24 elements: projection %.9f, full %.9f\n", projected, full);
  EXPECT_NEAR(projected, full, 1e-6);
}

// The reduction against the unreduced problem: the companion of M^-1 K and M^-1 G has two eigenvalues
// near zero (the symmetry and its Jordan partner, split by the statics' round-off) and otherwise the
// reduced spectrum. A soft chain keeps the unreduced companion well conditioned.
TEST(GyroscopicSpectrum, SymmetryRemovalKeepsEveryOtherEigenvalue) {
  const State state = branch_state(14.6789, 2, 8, 1e3);
  GyroscopicOptions dense;
  dense.method = Method::Dense;
  dense.eigenvalues = 12;
  const GyroscopicSpectrum reduced = spectrum(state, dense);
  const Eigen::MatrixXd m(state.model.mass());
  const Eigen::MatrixXd k(state.model.tangent_stiffness(state.q));
  const Eigen::MatrixXd g(state.model.gyroscopic_matrix());
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -m.ldlt().solve(k);
  a.bottomRightCorner(n, n) = -m.ldlt().solve(g);
  const Eigen::VectorXcd all = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  std::vector<Complex> upper;
  for (Complex l : all) {
    if (l.imag() >= 0.0) upper.push_back(l);
  }
  std::sort(upper.begin(), upper.end(), [](Complex x, Complex y) { return std::abs(x) < std::abs(y); });
  ASSERT_GE(upper.size(), 14u);
  EXPECT_LT(std::abs(upper[1]), 1e-3);  // the symmetry's pair
  for (std::size_t j = 0; j < 12; ++j) {
    const Complex expected = upper[j + 2];
    EXPECT_LE(std::abs(reduced.eigenvalues[j] - expected), 1e-7 * std::abs(expected)) << j << ": "
        << reduced.eigenvalues[j] << " vs " << expected;
  }
}

// The verdicts of modes 2 and 3 at the paper's cases and beyond, against the window map (mode 2 flutters on
// [19.388, 20.865], mode 3 on [30.092, 30.699] and [51.917, 55.953]; the lumped chain finds the same windows,
// tests/lumped): the paper's two forms, unstable in the plane, are stable in space; each state has the
// continuum's n - 1 negative directions in each block.
TEST(GyroscopicSpectrum, VerdictsOfModesTwoAndThreeFollowTheWindowMap) {
  struct Case {
    double alpha;
    int mode;
    Verdict verdict;
  };
  for (const Case c : {Case{10.0, 2, Verdict::Stable}, Case{14.6789, 2, Verdict::Stable}, Case{20.0, 2, Verdict::Flutter},
                       Case{30.0, 2, Verdict::Stable}, Case{25.0, 3, Verdict::Stable}, Case{30.4, 3, Verdict::Flutter},
                       Case{40.7747, 3, Verdict::Stable}, Case{50.0, 3, Verdict::Stable}, Case{53.9, 3, Verdict::Flutter},
                       Case{60.0, 3, Verdict::Stable}}) {
    const GyroscopicSpectrum s = spectrum(branch_state(c.alpha, c.mode, 64));
    EXPECT_EQ(s.verdict, c.verdict) << c.mode << " " << c.alpha;
    EXPECT_EQ(s.negative_in_plane, c.mode - 1) << c.mode << " " << c.alpha;
    EXPECT_EQ(s.negative_out_of_plane, c.mode - 1) << c.mode << " " << c.alpha;
    EXPECT_EQ(s.unstable_count, c.verdict == Verdict::Flutter ? 2 : 0) << c.mode << " " << c.alpha;
  }
}

}  // namespace
}  // namespace helicoseir::gyroscopic
