// The one-state API (planar statics embedded in space, then the spectrum) and the eigenvectors of the
// gyroscopic problem, checked on the full, unreduced matrices of the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <complex>
#include <cstdio>

#include "ancf/EquilibriumStability.hpp"
#include "common/Errors.hpp"
#include "gyroscopic/GyroscopicState.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::gyroscopic {
namespace {

using Complex = std::complex<double>;
using SparseMatrix = Eigen::SparseMatrix<double>;

GyroscopicState state_of(double alpha, int mode, int elements, GyroscopicOptions options) {
  ancf::AnalysisOptions analysis;
  analysis.elements = elements;
  GyroscopicState s = analyze_state(analysis, alpha, mode, options);
  EXPECT_TRUE(s.converged()) << s.detail;
  return s;
}

// The backward error of (lambda, x) for (lambda^2 M + lambda D + K) x = 0 with D = G + gamma M:
// |r| / ((|lambda|^2 |M| + |lambda| |D| + |K|) |x|), Frobenius norms, on the full matrices.
double backward_error(const ancf::CableModel<3>& model, const Eigen::VectorXd& q, double gamma, Complex lambda,
                      const Eigen::VectorXcd& x) {
  const SparseMatrix m = model.mass();
  const SparseMatrix k = model.tangent_stiffness(q);
  const SparseMatrix d = model.gyroscopic_matrix() + gamma * m;
  const Eigen::VectorXcd r = lambda * lambda * (m * x) + lambda * (d * x) + k * x;
  const double scale = std::norm(lambda) * m.norm() + std::abs(lambda) * d.norm() + k.norm();
  return r.norm() / (scale * x.norm());
}

struct Case {
  double alpha;
  int mode;
  double gamma;
  Method method;
};

// Every listed eigenvector: mass-normalized, its largest component real positive, and with a small backward
// error on the unreduced matrices: below 1e-15 for the full problem (Method::Dense, 24 elements; measured
// at most 1.6e-17), below 1e-9 for the projection (64 elements; measured at most 1.2e-10: the Ritz vectors
// carry a small error in the stiff axial directions, which |K| weighs). Each imaginary eigenvalue's Krein
// sign is the sign of the energy x^H (K + W^2 M) x computed with the full matrices.
TEST(GyroscopicState, EigenvectorsSolveTheFullQuadraticProblem) {
  for (const Case c : {Case{14.6789, 2, 0.0, Method::Projection}, Case{20.0, 2, 0.0, Method::Projection},
                       Case{40.7747, 3, 0.0, Method::Projection}, Case{20.0, 2, 0.5, Method::Projection},
                       Case{14.6789, 2, 0.0, Method::Dense}, Case{20.0, 2, 0.0, Method::Dense},
                       Case{20.0, 2, 0.5, Method::Dense}, Case{0.8, 0, 0.0, Method::Projection}}) {
    const int elements = c.method == Method::Dense ? 24 : 64;
    GyroscopicOptions options;
    options.eigenvectors = true;
    options.damping = c.gamma;
    options.method = c.method;
    const GyroscopicState s = state_of(c.alpha, c.mode, elements, options);
    ancf::AnalysisOptions analysis;
    analysis.elements = elements;
    const ancf::CableModel<3> model = ancf::make_model<3>(c.alpha, analysis);
    const GyroscopicSpectrum& sp = s.spectrum;
    ASSERT_EQ(sp.eigenvectors.cols(), static_cast<Eigen::Index>(sp.eigenvalues.size()));
    ASSERT_EQ(sp.eigenvectors.rows(), model.dof());
    const SparseMatrix m = model.mass();
    const SparseMatrix k = model.tangent_stiffness(s.q);
    double worst = 0.0;
    for (Eigen::Index j = 0; j < sp.eigenvectors.cols(); ++j) {
      const Eigen::VectorXcd x = sp.eigenvectors.col(j);
      const Complex l = sp.eigenvalues[static_cast<std::size_t>(j)];
      EXPECT_NEAR(x.dot(m * x).real(), 1.0, 1e-12) << c.alpha << " " << j;
      Eigen::Index largest = 0;
      x.cwiseAbs().maxCoeff(&largest);
      EXPECT_EQ(x[largest].imag(), 0.0);
      EXPECT_GT(x[largest].real(), 0.0);
      const double error = backward_error(model, s.q, c.gamma, l, x);
      worst = std::max(worst, error);
      EXPECT_LT(error, c.method == Method::Dense ? 1e-15 : 1e-9) << "alpha " << c.alpha << " mode " << c.mode << " gamma " << c.gamma << " " << j << ": " << l;
      if (c.gamma == 0.0 && l.real() == 0.0) {
        const double energy = x.dot(k * x).real() + l.imag() * l.imag() * x.dot(m * x).real();
        EXPECT_EQ(energy > 0.0 ? 1 : -1, sp.krein[static_cast<std::size_t>(j)]) << c.alpha << " " << j << " " << l;
      }
    }
    std::printf("alpha %.4f mode %d gamma %.1f %s: worst backward error %.2e over %td eigenvectors\n", c.alpha,
                c.mode, c.gamma, c.method == Method::Dense ? "dense" : "projected", worst, sp.eigenvectors.cols());
  }
}

// The projection's eigenvectors against the full problem's (Method::Dense) on 24 elements, both
// normalized alike (unit M-norm, the same phase rule), so that the difference is the projection's error:
// |x_projected - x_dense|_M below 1e-4 (measured: at most 6e-6 at the stable alpha 14.6789, 2.4e-5 for
// the flutter pair at alpha 20, which has just left its collision and is the most sensitive).
TEST(GyroscopicState, ProjectedEigenvectorsAgreeWithTheFullProblem) {
  for (auto [alpha, mode] : {std::pair{14.6789, 2}, std::pair{20.0, 2}}) {
    GyroscopicOptions options;
    options.eigenvectors = true;
    const GyroscopicState projected = state_of(alpha, mode, 24, options);
    options.method = Method::Dense;
    const GyroscopicState dense = state_of(alpha, mode, 24, options);
    ancf::AnalysisOptions analysis;
    analysis.elements = 24;
    const SparseMatrix m = ancf::make_model<3>(alpha, analysis).mass();
    for (Eigen::Index j = 0; j < 12; ++j) {
      const Eigen::VectorXcd e = projected.spectrum.eigenvectors.col(j) - dense.spectrum.eigenvectors.col(j);
      const double distance = std::sqrt(e.dot(m * e).real());
      EXPECT_LT(distance, 1e-4) << alpha << " " << j;
    }
  }
}

// Two routes to the same state: the planar statics embedded at z = 0 (analyze_state) and the statics of the
// spatial model from the planar shooting start (which keeps z = 0 exactly) give the same spectrum.
TEST(GyroscopicState, PlanarStaticsEmbeddedMatchTheSpatialStatics) {
  for (auto [alpha, mode] : {std::pair{14.6789, 2}, std::pair{20.0, 2}, std::pair{40.7747, 3}}) {
    ancf::AnalysisOptions analysis;
    const GyroscopicState s = state_of(alpha, mode, analysis.elements, {});
    const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, mode);
    const ancf::CableModel<3> model = ancf::make_model<3>(e.alpha, analysis);
    const Eigen::VectorXd q = ancf::analyze_equilibrium(model, e, analysis).q;
    EXPECT_LE((q - s.q).lpNorm<Eigen::Infinity>(), 1e-9) << alpha;
    const GyroscopicSpectrum direct = gyroscopic_spectrum(model, q, {});
    ASSERT_EQ(direct.eigenvalues.size(), s.spectrum.eigenvalues.size());
    for (std::size_t j = 0; j < direct.eigenvalues.size(); ++j) {
      EXPECT_LE(std::abs(direct.eigenvalues[j] - s.spectrum.eigenvalues[j]), 1e-7 * std::abs(direct.eigenvalues[j]))
          << alpha << " " << j;
    }
    EXPECT_EQ(direct.verdict, s.spectrum.verdict);
    EXPECT_EQ(s.planar.mode, mode);
    EXPECT_EQ(s.elements, analysis.elements);
    EXPECT_NEAR(s.planar.y_free, s.planar.y_free_shooting, 1e-3) << alpha;
  }
}

TEST(GyroscopicState, VerticalStateIsStableBelowTheFirstBranchPoint) {
  const GyroscopicState s = state_of(1.0, 0, 32, {});
  EXPECT_EQ(s.spectrum.verdict, Verdict::Stable);
  EXPECT_FALSE(s.spectrum.symmetry_removed);
  ancf::AnalysisOptions analysis;
  analysis.elements = 32;
  EXPECT_EQ(s.q.size(), ancf::make_model<3>(1.0, analysis).dof());
  EXPECT_EQ(s.q.lpNorm<Eigen::Infinity>(), s.planar.q.lpNorm<Eigen::Infinity>());
}

TEST(GyroscopicState, ModeBelowItsBranchPointIsAbsent) {
  const double alpha_2 = shooting::ContinuumReference().critical_alpha(2);
  const GyroscopicState s = analyze_state(ancf::AnalysisOptions{}, 0.9 * alpha_2, 2, {});
  EXPECT_FALSE(s.converged());
  EXPECT_EQ(s.failure, StateFailure::ModeAbsent);
  EXPECT_FALSE(s.detail.empty());
}

bool has(const std::vector<StateWarning>& w, StateWarning x) { return std::find(w.begin(), w.end(), x) != w.end(); }

// Too coarse a mesh: spurious compression gives an extra negative out-of-plane direction and a false
// divergence (measured, negative in/out of plane: mode 3 at alpha 100 on 8 elements 3/4 where the
// continuum has 2/2, growth 58; mode 5 at alpha 150
// on 16 elements 4/5, growth 30), flagged; on 32 and 64 elements the counts are the continuum's, 2/2 and
// 4/4, the verdict stable, and nothing is flagged (32 is flag-free for modes 1-5 to alpha 100, so the
// planar default, 64 to alpha 100, has a factor 2 of margin in space too).
TEST(GyroscopicState, CoarseMeshFalseDivergenceIsFlagged) {
  for (auto [alpha, mode, coarse] : {std::tuple{100.0, 3, 8}, std::tuple{150.0, 5, 16}}) {
    const GyroscopicState bad = state_of(alpha, mode, coarse, {});
    EXPECT_GT(bad.spectrum.negative_out_of_plane, mode - 1) << alpha;
    EXPECT_EQ(bad.spectrum.verdict, Verdict::Divergence) << alpha;
    EXPECT_TRUE(has(bad.warnings, StateWarning::OutOfPlaneCountMismatch)) << alpha;
    const GyroscopicState good = state_of(alpha, mode, 64, {});
    EXPECT_EQ(good.spectrum.negative_out_of_plane, mode - 1) << alpha;
    EXPECT_EQ(good.spectrum.verdict, Verdict::Stable) << alpha;
    EXPECT_TRUE(good.warnings.empty()) << alpha;
  }
  EXPECT_EQ(continuum_negative_count(0, 10.0), 2);  // alpha_1 = 1.45, alpha_2 = 7.62 below 10
}

// The pair order at the branch points (StateWarning::FrequencyPairReversed): the lumped chain on 400 beads
// reverses every pair of mode 5 and gives it a false flutter window next to alpha_5 (tests/lumped; alpha
// 55.78: flutter, growth 1.1e-3), which is now flagged; 1600 beads keep every pair of modes 2-5 in the
// continuum's order, and so does the ANCF cable on 16 and 128 elements (its W_k^h converge from above).
TEST(GyroscopicState, AReversedFrequencyPairIsFlagged) {
  using lumped::ModelKind;
  ancf::AnalysisOptions beads;
  beads.elements = 400;
  EXPECT_TRUE(frequency_pairs_reversed(beads, 5, ModelKind::Lumped));
  const GyroscopicState false_window = analyze_state(beads, 55.78, 5, {}, ModelKind::Lumped);
  ASSERT_TRUE(false_window.converged()) << false_window.detail;
  EXPECT_EQ(false_window.spectrum.verdict, Verdict::Flutter);
  EXPECT_TRUE(has(false_window.warnings, StateWarning::FrequencyPairReversed));
  beads.elements = 1600;
  const GyroscopicState kept = analyze_state(beads, 55.78, 5, {}, ModelKind::Lumped);
  ASSERT_TRUE(kept.converged()) << kept.detail;
  EXPECT_EQ(kept.spectrum.verdict, Verdict::Stable);
  EXPECT_FALSE(has(kept.warnings, StateWarning::FrequencyPairReversed));
  for (int mode = 0; mode <= 5; ++mode) {
    EXPECT_FALSE(frequency_pairs_reversed(beads, mode, ModelKind::Lumped)) << mode;
    for (int elements : {16, 128}) {
      ancf::AnalysisOptions cable;
      cable.elements = elements;
      EXPECT_FALSE(frequency_pairs_reversed(cable, mode, ModelKind::Ancf)) << mode << " " << elements;
    }
  }
}

// A state whose default mesh is too coarse for its shape (mode 10 at alpha 1e3: 1.9 rad per element on
// 256 elements, where the planar statics fail) is solved, with refine_mesh_for_shape, on the mesh that
// follows it, planar statics and spectrum alike: the continuum's 9 negative directions in each block, and
// the spectrum of a direct solve on that mesh, bit for bit (the spectrum of the refined q on the model in
// space of the coarse mesh could not even be formed).
TEST(GyroscopicState, AMeshTooCoarseForTheShapeIsRefinedWhenAllowed) {
  ancf::AnalysisOptions analysis;
  analysis.elements = 256;
  analysis.refine_mesh_for_shape = true;
  const GyroscopicState s = analyze_state(analysis, 1e3, 10, {});
  ASSERT_TRUE(s.converged()) << s.detail;
  EXPECT_EQ(s.planar.refined_from, 256);
  EXPECT_GT(s.elements, 256);
  EXPECT_EQ(s.elements, s.planar.elements);
  EXPECT_EQ(s.spectrum.negative_in_plane, 9);
  EXPECT_EQ(s.spectrum.negative_out_of_plane, 9);
  EXPECT_TRUE(s.warnings.empty());
  const GyroscopicState direct = state_of(1e3, 10, s.elements, {});
  EXPECT_EQ(direct.planar.refined_from, 0);
  EXPECT_EQ(direct.spectrum.eigenvalues, s.spectrum.eigenvalues);
  analysis.refine_mesh_for_shape = false;
  const GyroscopicState kept = analyze_state(analysis, 1e3, 10, {});
  EXPECT_EQ(kept.failure, StateFailure::Statics);
  EXPECT_NE(kept.detail.find("use --elements " + std::to_string(s.elements)), std::string::npos) << kept.detail;
}

TEST(GyroscopicState, InvalidInputThrows) {
  EXPECT_THROW(analyze_state(ancf::AnalysisOptions{}, -1.0, 1, {}), InputError);
  EXPECT_THROW(analyze_state(ancf::AnalysisOptions{}, 5.0, -1, {}), InputError);
  GyroscopicOptions bad;
  bad.damping = -1.0;
  EXPECT_THROW(analyze_state(ancf::AnalysisOptions{}, 5.0, 1, bad), InputError);
}

}  // namespace
}  // namespace helicoseir::gyroscopic
