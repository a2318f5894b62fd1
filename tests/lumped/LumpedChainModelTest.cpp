// The lumped chain (bead-spring) as a discrete model: residual and tangent against central differences,
// symmetry, the rotation about the axis, the undamped rotating-frame energy, the exact vertical state; and
// its convergence to the continuum: the hanging chain's frequencies (Bessel zeros) at second order in 1/N,
// in the plane and, in the rotating frame, in space; the planar equilibria's free-end radius against the
// shooting solution; the stiffness counts of modes 1-4 and Kelvin-Tait-Chetaev.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "ancf/DiscreteModel.hpp"
#include "ancf/EquilibriumStability.hpp"
#include "ancf/ModalStability.hpp"
#include "ancf/StaticSolver.hpp"
#include "common/Errors.hpp"
#include "dynamics/GeneralizedAlpha.hpp"
#include "dynamics/RotatingChain.hpp"
#include "gyroscopic/GyroscopicSpectrum.hpp"
#include "linear/BesselLinearization.hpp"
#include "lumped/LumpedChainModel.hpp"
#include "lumped/ModelKind.hpp"
#include "report/StabilityReport.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"
#include "support/FiniteDifference.hpp"
#include "LumpedStates.hpp"

namespace helicoseir::lumped {
namespace {

static_assert(ancf::DiscreteChainModel<LumpedChainModel<2>> && ancf::DiscreteChainModel<LumpedChainModel<3>>);

// Elastic, gravity and centrifugal forces of one order (a soft chain in SI-like units).
chain::ChainProperties soft_chain() {
  chain::ChainProperties p;
  p.length = 1.3;
  p.density = 0.8;
  p.axial_stiffness = 50.0;
  p.gravity = 9.81;
  p.omega = 3.0;
  return p;
}

// Beads on a smooth, slightly stretched curve that leaves the plane (no equilibrium).
template <int Dim>
Eigen::VectorXd bent_beads(const LumpedChainModel<Dim>& model) {
  Eigen::VectorXd q(model.dof());
  for (int j = 0; j < model.beads(); ++j) {
    const double s = (j + 1) * model.spring_length();
    const Eigen::Vector3d r(1.01 * s, 0.2 * std::sin(2.0 * s), 0.15 * s * s);
    q.segment<Dim>(Dim * j) = r.head<Dim>();
  }
  return q;
}

template <class Model>
class LumpedModel : public ::testing::Test {};
using Dimensions = ::testing::Types<LumpedChainModel<2>, LumpedChainModel<3>>;
TYPED_TEST_SUITE(LumpedModel, Dimensions);

TYPED_TEST(LumpedModel, ResidualIsTheGradientAndTangentTheSymmetricJacobian) {
  const TypeParam model(soft_chain(), 5);
  const Eigen::VectorXd q = bent_beads(model);
  const Eigen::VectorXd r = model.static_residual(q);
  const auto energy = [&](const Eigen::VectorXd& x) { return model.potential_energy(x); };
  EXPECT_LT((testing::numeric_gradient(energy, q) - r).norm(), 1e-8 * r.norm());
  const Eigen::MatrixXd k(model.tangent_stiffness(q));
  const auto residual = [&](const Eigen::VectorXd& x) { return model.static_residual(x); };
  EXPECT_LT((testing::numeric_jacobian(residual, q) - k).norm(), 1e-8 * k.norm());
  EXPECT_EQ((k - k.transpose()).norm(), 0.0);  // assembled from symmetric blocks
  // The pattern is reused: a second call into the same matrix gives the same values.
  Eigen::SparseMatrix<double> reused = model.tangent_stiffness(bent_beads(model) * 1.1);
  model.tangent_stiffness(q, reused);
  EXPECT_EQ((Eigen::MatrixXd(reused) - k).norm(), 0.0);
  // The mass is diagonal and positive, mu l in total with half a piece at the free end.
  const Eigen::SparseMatrix<double>& m = model.mass();
  EXPECT_EQ(m.nonZeros(), model.dof());
  EXPECT_GT(m.diagonal().minCoeff(), 0.0);
  const double chain_mass = soft_chain().density * soft_chain().length;
  EXPECT_NEAR(m.diagonal().sum() / TypeParam::kDimension, chain_mass * (1.0 - 0.5 / model.beads()), 1e-14);
}

// The vertical state is an exact equilibrium (each spring carries the weight below it) at every omega, and
// the tension of each spring is that weight, the continuum's tension at the spring's midpoint.
TYPED_TEST(LumpedModel, VerticalStateIsExactAndCarriesTheWeightBelow) {
  const TypeParam model(chain::dimensionless_chain(7.0, 1e3), 8);
  const Eigen::VectorXd q = model.vertical_state();
  EXPECT_LT(model.static_residual(q).template lpNorm<Eigen::Infinity>(), 1e-11);
  const std::vector<double> t = model.quadrature_tensions(q);
  const std::vector<double> s = model.quadrature_arc_lengths();
  ASSERT_EQ(t.size(), 8u);
  for (std::size_t j = 0; j < t.size(); ++j) EXPECT_NEAR(t[j], 1.0 - s[j], 1e-12) << j;
  EXPECT_EQ(model.node_positions(q).size(), 9u);
  EXPECT_EQ(model.centerline(q, 4).size(), 33u);
  EXPECT_EQ(model.free_end_position(q), model.node_positions(q).back());
}

// The rotation about the axis: the energy is invariant under finite rotations, the generator is their
// derivative (central difference in the angle, error phi^2 / 6 |q|), and at an equilibrium in space it is a
// null vector of the tangent.
TEST(LumpedModel, TheRotationAboutTheAxisIsASymmetryInSpace) {
  const LumpedChainModel<3> model(soft_chain(), 6);
  const Eigen::VectorXd q = bent_beads(model);
  const auto turned = [&](double phi) {
    Eigen::VectorXd r = q;
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (int j = 0; j < model.beads(); ++j) r.segment<3>(3 * j) = rotation * q.segment<3>(3 * j);
    return r;
  };
  const double u = model.potential_energy(q);
  for (double phi : {0.3, 1.0, 3.0}) EXPECT_NEAR(model.potential_energy(turned(phi)), u, 1e-12 * std::abs(u));
  const double phi = 1e-4;
  const Eigen::VectorXd derivative = (turned(phi) - turned(-phi)) / (2.0 * phi);
  EXPECT_LT((derivative - model.rotation_generator(q)).norm(), 1e-8 * q.norm());
  EXPECT_NEAR(model.static_residual(q).dot(model.rotation_generator(q)), 0.0, 1e-12 * model.static_residual(q).norm() * q.norm());
  // G = 2 omega M J: skew, and J the generator's matrix.
  const Eigen::MatrixXd g(model.gyroscopic_matrix());
  EXPECT_EQ((g + g.transpose()).norm(), 0.0);
  EXPECT_LT((g * q - 2.0 * soft_chain().omega * (model.mass() * model.rotation_generator(q))).norm(), 1e-14 * g.norm() * q.norm());

  const auto state = testing::lumped_state<3>(14.6789, 2, 40);
  const Eigen::VectorXd generator = state.model.rotation_generator(state.q);
  const Eigen::SparseMatrix<double> k = state.model.tangent_stiffness(state.q);
  EXPECT_LT((k * generator).norm(), 1e-6 * Eigen::MatrixXd(k).norm() * generator.norm());
}

TEST(LumpedModel, PlaneHasNoRotationAndNoCoriolisForce) {
  const LumpedChainModel<2> model(soft_chain(), 4);
  EXPECT_EQ(model.rotation_generator(bent_beads(model)).norm(), 0.0);
  EXPECT_EQ(model.gyroscopic_matrix().nonZeros(), 0);
}

// Without damping the rotating-frame energy is an integral of motion (G does no work): the trapezoidal
// generalized-alpha (rho_inf = 1) keeps it to 1e-3 over 200 steps, as for the ANCF cable.
TYPED_TEST(LumpedModel, UndampedDynamicsConserveTheRotatingFrameEnergy) {
  chain::ChainProperties p = soft_chain();
  p.axial_stiffness = 200.0;
  const TypeParam model(p, 6);
  const dynamics::RotatingChain<TypeParam> system(model, 0.0);
  dynamics::GeneralizedAlpha stepper(system, {.rho_infinity = 1.0, .newton_tolerance = 1e-12});
  dynamics::State state = stepper.initial_state(0.0, bent_beads(model), Eigen::VectorXd::Zero(model.dof()));
  const double e0 = dynamics::total_energy(system, state);
  double drift = 0.0;
  for (int step = 0; step < 200; ++step) {
    dynamics::State next;
    ASSERT_TRUE(stepper.step(state, 1e-3, next).converged);
    state = next;
    drift = std::max(drift, std::abs(dynamics::total_energy(system, state) - e0) / std::abs(e0));
  }
  std::printf("lumped %dD: largest relative energy drift over 200 steps: %.3e\n", TypeParam::kDimension, drift);
  EXPECT_LT(drift, 1e-3);
}

// The start from a continuum equilibrium is the discrete equilibrium itself (hung from the free end at the
// secant's radius): the statics' one Newton step does not move it beyond round-off, on coarse and fine
// chains, for modes 1-4.
TEST(LumpedModel, StartFromTheContinuumIsTheDiscreteEquilibrium) {
  const shooting::ContinuumReference continuum;
  for (int mode = 1; mode <= 4; ++mode) {
    const double alpha = 1.3 * continuum.critical_alpha(mode);
    const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, mode);
    for (int beads : {30, 400}) {
      const LumpedChainModel<3> model(chain::dimensionless_chain(alpha), beads);
      const Eigen::VectorXd start = model.from_equilibrium(e);
      const ancf::StaticSolution statics = ancf::solve_static(model, start);
      EXPECT_LE(statics.iterations, 1) << mode << " " << beads << ": residual " << statics.residual;
      EXPECT_LT((statics.q - start).lpNorm<Eigen::Infinity>(), 1e-9) << mode << " " << beads;
      EXPECT_NEAR(model.free_end_position(start)[1], e.y_free, 0.05 * e.y_free) << mode << " " << beads;
      EXPECT_EQ(model.free_end_position(start)[2], 0.0);
    }
  }
}

// The equilibrium of a nearby alpha meets the statics' round-off floor on 400 beads (EA / h amplifies the
// rounding of the positions) while it is off coherently along the soft lateral modes: the statics must
// still move it to this alpha's equilibrium, the one hung from the free end (an independent construction).
TEST(LumpedModel, TheEquilibriumOfANearbyAlphaIsMovedToThisAlphasOne) {
  const double alpha = 48.72, nearby = 48.725;
  const auto hung = [](double a) {
    const LumpedChainModel<2> model(chain::dimensionless_chain(a), 400);
    return std::pair{model, model.from_equilibrium(shooting::ShootingSolver().solve(a, 4))};
  };
  const auto [model, exact] = hung(alpha);
  const Eigen::VectorXd neighbour = hung(nearby).second;
  const double y = model.free_end_position(exact)[1];
  ASSERT_GT(std::abs(model.free_end_position(neighbour)[1] - y), 1e-6 * y);
  const ancf::StaticSolution statics = ancf::solve_static(model, neighbour);
  std::printf("mode 4, 400 beads: y_free %.12f at %.3f, %.12f at %.3f, the statics from the latter %.12f\n", y,
              alpha, model.free_end_position(neighbour)[1], nearby, model.free_end_position(statics.q)[1]);
  EXPECT_NEAR(model.free_end_position(statics.q)[1], y, 1e-8 * y);  // measured 4.2e-9; 1.5e-4 unmoved
}

TEST(LumpedModel, RefusesBendingStiffnessAndBadBeadCounts) {
  chain::ChainProperties stiff = chain::dimensionless_chain(2.0);
  stiff.bending_stiffness = 0.01;
  EXPECT_THROW(LumpedChainModel<2>(stiff, 10), InputError);
  EXPECT_THROW(LumpedChainModel<3>(chain::dimensionless_chain(2.0), 0), InputError);
  const LumpedChainModel<2> model(chain::dimensionless_chain(2.0), 10);
  const shooting::Equilibrium other = shooting::ShootingSolver().solve(3.0, 1);
  EXPECT_THROW(model.from_equilibrium(other), InputError);
}

TEST(ModelKind, ParsesTheTwoNamesAndRefusesOthers) {
  EXPECT_EQ(parse_model_kind("ancf"), ModelKind::Ancf);
  EXPECT_EQ(parse_model_kind("lumped"), ModelKind::Lumped);
  for (ModelKind k : {ModelKind::Ancf, ModelKind::Lumped}) EXPECT_EQ(parse_model_kind(model_kind_name(k)), k);
  try {
    parse_model_kind("ANCF2");
    FAIL() << "accepted ANCF2";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'ANCF2' is not a model"), std::string::npos) << what;
    EXPECT_NE(what.find("ancf"), std::string::npos) << what;
    EXPECT_NE(what.find("lumped"), std::string::npos) << what;
  }
}

// ---- convergence to the continuum ----

// The observed order of a quantity whose error is e1 on N beads and e2 on 2N.
double observed_order(double e1, double e2) { return std::log2(e1 / e2); }

constexpr int kBeadCounts[] = {25, 50, 100, 200};
// A stiff chain, so that the stretch (T / EA) stays far below the discretization error.
constexpr double kInextensible = 1e8;

// The hanging chain (omega = 0): K v = W^2 M v at the vertical state, W_k -> (j0k / 2) sqrt(g / l).
TEST(LumpedConvergence, HangingChainFrequenciesConvergeAtSecondOrder) {
  std::vector<std::vector<double>> errors;
  std::printf("hanging chain, planar: |W_k - j0k/2| against beads\n   N      k=1        k=2        k=3        k=4\n");
  for (int beads : kBeadCounts) {
    const LumpedChainModel<2> model(chain::dimensionless_chain(0.0, kInextensible), beads);
    ancf::StabilityOptions options;
    options.tolerance = 1e-13;
    const ancf::ModalResult modes = ancf::modal_analysis(model.tangent_stiffness(model.vertical_state()), model.mass(), -1.0, options);
    std::vector<double> e;
    for (int k = 1; k <= 4; ++k) e.push_back(std::abs(std::sqrt(modes.eigenvalues.at(k - 1)) - linear::bessel_zero_j0(k) / 2.0));
    std::printf("%4d  %.3e  %.3e  %.3e  %.3e\n", beads, e[0], e[1], e[2], e[3]);
    errors.push_back(e);
  }
  for (std::size_t n = 1; n < errors.size(); ++n) {
    for (int k = 0; k < 4; ++k) {
      const double order = observed_order(errors[n - 1][k], errors[n][k]);
      std::printf("order k=%d, N=%d->%d: %.3f\n", k + 1, kBeadCounts[n - 1], kBeadCounts[n], order);
      if (n == errors.size() - 1) {
        EXPECT_NEAR(order, 2.0, 0.1) << "k = " << k + 1;
      }
    }
  }
  // On 200 beads the frequencies are within 1e-3 of themselves (measured 7e-6 for k = 1 to 9.8e-4 for k = 4).
  for (int k = 1; k <= 4; ++k) EXPECT_LT(errors.back()[k - 1], 1e-3 * linear::bessel_zero_j0(k) / 2.0) << k;
}

// In space, in the rotating frame, the vertical state oscillates at |W_k - omega| and W_k + omega: every
// eigenvalue on the imaginary axis, the error of the frequencies falling at second order in 1/N.
TEST(LumpedConvergence, VerticalStateInSpaceOscillatesAtTheRotatingFrameFrequencies) {
  for (double alpha : {0.5, 1.2}) {
    const double omega = std::sqrt(alpha);
    std::vector<double> worst;
    for (int beads : {50, 100, 200}) {
      const LumpedChainModel<3> model(chain::dimensionless_chain(alpha, kInextensible), beads);
      gyroscopic::GyroscopicOptions options;
      options.eigenvalues = 20;
      const gyroscopic::GyroscopicSpectrum s = gyroscopic::gyroscopic_spectrum(model, model.vertical_state(), options);
      ASSERT_TRUE(s.converged()) << s.detail;
      EXPECT_EQ(s.verdict, gyroscopic::Verdict::Stable);
      for (std::complex<double> l : s.eigenvalues) EXPECT_LE(std::abs(l.real()), 1e-10 * std::abs(l)) << l;
      double e = 0.0;
      for (int k = 1; k <= 4; ++k) {
        const double w = linear::bessel_zero_j0(k) / 2.0;
        for (double expected : {std::abs(w - omega), w + omega}) {
          double nearest = INFINITY;
          for (std::complex<double> l : s.eigenvalues) nearest = std::min(nearest, std::abs(l.imag() - expected));
          e = std::max(e, nearest);
        }
      }
      std::printf("space, alpha %.1f, %d beads: largest frequency error %.3e\n", alpha, beads, e);
      worst.push_back(e);
    }
    EXPECT_NEAR(observed_order(worst[1], worst[2]), 2.0, 0.15) << alpha;
    // The largest error is W_4's, as in the plane (measured 5.8e-3 on 200 beads, 1e-3 of W_4).
    EXPECT_LT(worst[2], 1.1e-3 * linear::bessel_zero_j0(4) / 2.0) << alpha;
  }
}

// The planar equilibria of modes 1-3: the free-end radius converges to the shooting solution's at second
// order in 1/N (measured 1.9 from 100 to 200 beads; mode 1 at high alpha is left out, its error reaches the
// stretch of the chain, 1e-7 at EA = 1e8, by 200 beads). On 200 beads within 1e-5 l (measured up to 7.8e-6).
TEST(LumpedConvergence, PlanarEquilibriaConvergeToTheShootingSolution) {
  for (auto [alpha, mode] : {std::pair{5.0, 1}, std::pair{14.6789, 2}, std::pair{20.0, 2}, std::pair{40.7747, 3}}) {
    const double exact = shooting::ShootingSolver().solve(alpha, mode).y_free;
    std::vector<double> errors;
    for (int beads : {50, 100, 200}) {
      const double y = testing::lumped_state<2>(alpha, mode, beads, kInextensible).y_free;
      errors.push_back(std::abs(y - exact));
      std::printf("mode %d alpha %.4f, %d beads: y_free %.9f, shooting %.9f, error %.3e\n", mode, alpha, beads, y, exact,
                  errors.back());
    }
    EXPECT_NEAR(observed_order(errors[1], errors[2]), 2.0, 0.2) << mode << " " << alpha;
    EXPECT_LT(errors[2], 1e-5) << mode << " " << alpha;
  }
}

// The chain's own branch points (the vertical state's lateral eigenvalues) lie below the continuum's, and
// converge to them at second order in 1/N (measured 1.97 to 2.06 for modes 2-5 from 100 to 800 beads; mode
// 4 on 400 beads: 34.7432, 0.0169 below alpha_4). Mode 1 is left out: its shift reaches the round-off of
// the eigenvalues by 400 beads.
TEST(LumpedConvergence, BranchPointsConvergeToTheContinuumAtSecondOrder) {
  for (int mode = 2; mode <= 5; ++mode) {
    const double critical = linear::critical_alpha(mode);
    std::vector<double> shifts;
    for (int beads : {100, 200, 400, 800}) {
      const LumpedChainModel<2> model(chain::dimensionless_chain(critical, kInextensible), beads);
      shifts.push_back(ancf::discrete_branch_point(model, mode, ancf::AnalysisOptions{}) - critical);
      std::printf("mode %d, %d beads: alpha_n^h - alpha_n = %.4e\n", mode, beads, shifts.back());
      EXPECT_LT(shifts.back(), 0.0) << mode << " " << beads;
    }
    for (std::size_t k = 1; k < shifts.size(); ++k) EXPECT_NEAR(observed_order(shifts[k - 1], shifts[k]), 2.0, 0.1) << mode;
  }
}

// The hanging chain's lateral frequencies W_1 .. W_count on `beads` (omega = 0, the CLI's EA = 1e6), ascending.
std::vector<double> hanging_frequencies(int beads, int count) {
  const LumpedChainModel<2> model(chain::dimensionless_chain(0.0), beads);
  ancf::StabilityOptions options;
  options.eigenvalues = count;
  options.tolerance = 1e-13;
  const ancf::ModalResult modes = ancf::modal_analysis(model.tangent_stiffness(model.vertical_state()), model.mass(), -1.0, options);
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(std::sqrt(modes.eigenvalues.at(k)));
  return w;
}

// At mode n's branch point (omega = W_n) the vertical state's rotating-frame frequencies omega - W_(n-m) and
// W_(n+m) - omega have opposite Krein signature and nearly coincide (the zeros of J0 are nearly evenly
// spaced): their difference d = W_(n+m) + W_(n-m) - 2 W_n is positive in the continuum (3.8e-4 for n = 5,
// m = 1, the smallest of modes 1-5). On the bent branch that gap widens; where the beads reverse it (they
// lower the high W_k at second order in 1/N), the pair crosses on the branch, and crossing it collides:
// a false flutter window next to the branch point (mode 5 on 400 beads: [55.738, 55.822], the pairs m = 2 at
// frequency pi and m = 3 at 3 pi / 2; measured d = -1.7e-3, -6.8e-3, -1.5e-2, -2.0e-2 for m = 1..4). Mode 4's
// m = 1, 2 are reversed on 400 beads too (-4.8e-4, -1.3e-3) and mode 5's m = 1, 2 on 800 (-1.3e-4, -3.1e-4),
// but no window shows there above alpha_n: the chain's branch point lies 0.017 and 0.014 below alpha_n, and
// no state is computed below alpha_n, where the continuum has no such mode. The default beads keep every pair
// of modes 2-5 in the continuum's order (measured d = 2.6e-4 for n = 5, m = 1 on 1600 beads, the closest);
// the error of d falls at second order in 1/N (400 to 1600).
TEST(LumpedConvergence, TheDefaultBeadsKeepTheOrderOfTheFrequencyPairsAtEveryBranchPoint) {
  constexpr int kLastMode = 5;
  const std::vector<double> coarse = hanging_frequencies(400, 2 * kLastMode - 1);
  const std::vector<double> fine = hanging_frequencies(report::kDefaultBeads, 2 * kLastMode - 1);
  const auto gap = [](const std::vector<double>& w, int n, int m) { return w[n + m - 1] + w[n - m - 1] - 2.0 * w[n - 1]; };
  for (int n = 2; n <= kLastMode; ++n) {
    for (int m = 1; m < n; ++m) {
      const double continuum =
          (linear::bessel_zero_j0(n + m) + linear::bessel_zero_j0(n - m) - 2.0 * linear::bessel_zero_j0(n)) / 2.0;
      const double on_coarse = gap(coarse, n, m), on_fine = gap(fine, n, m);
      const double order = std::log(std::abs(on_coarse - continuum) / std::abs(on_fine - continuum)) /
                           std::log(report::kDefaultBeads / 400.0);
      std::printf("mode %d, m = %d: d continuum %.4e, 400 beads %.4e, %d beads %.4e, order %.3f\n", n, m, continuum,
                  on_coarse, report::kDefaultBeads, on_fine, order);
      ASSERT_GT(continuum, 0.0) << n << " " << m;
      EXPECT_GT(on_fine, 0.0) << n << " " << m;
      EXPECT_NEAR(order, 2.0, 0.1) << n << " " << m;
      // The diagnosis of the false window: on 400 beads every pair of mode 5 is reversed.
      if (n == kLastMode) {
        EXPECT_LT(on_coarse, 0.0) << m;
      }
    }
  }
}

// Near the chain's own branch point (below alpha_n) its amplitude is far above the continuum's: the onset
// start rescales the discrete equilibrium hung from the free end (already at the discrete amplitude) and
// must land on that equilibrium (mode 4 on 400 beads was refused at these alphas, alpha 35.00992 in the
// sweep of modes 1-5), and follow the onset law y^2 = c (alpha - alpha_4^h) of the chain's own branch
// point (c within 2%: measured 0.6%). 1e-6 above alpha_4 (24 times the continuum's amplitude) the
// hung chain is no reference: its secant stops on the round-off floor near the axis.
TEST(LumpedModel, TheStatesAboveAlphaNNearTheChainsOwnBranchPointAreFound) {
  const double own = ancf::discrete_branch_point(LumpedChainModel<2>(chain::dimensionless_chain(34.76), 400), 4, {});
  std::vector<double> law;
  for (double alpha : {34.7601, 34.77, 34.9, 35.00992}) {
    const LumpedChainModel<2> model(chain::dimensionless_chain(alpha), 400);
    const shooting::Equilibrium e = shooting::ShootingSolver(ancf::seed_shooting_options()).solve(alpha, 4);
    const ancf::EquilibriumStability s = ancf::analyze_equilibrium(model, e, ancf::AnalysisOptions{});
    const double hung = model.free_end_position(model.from_equilibrium(e))[1];
    std::printf("mode 4, 400 beads, alpha %.5f: y_free %.6e, hung %.6e, continuum %.6e\n", alpha, s.y_free, hung, e.y_free);
    if (alpha > 34.761) {
      EXPECT_NEAR(s.y_free, hung, 1e-8 * hung) << alpha;
    }
    EXPECT_GT(s.y_free, 1.02 * e.y_free) << alpha;
    EXPECT_EQ(s.modal.unstable_count, 3) << alpha;
    law.push_back(s.y_free * s.y_free / (alpha - own));
  }
  for (double c : law) EXPECT_NEAR(c, law.front(), 2e-2 * law.front());
}

// Mode n: n - 1 negative stiffness directions in its plane and n - 1 out of it; with damping relative to
// the rotating frame the count of eigenvalues with positive real part is their sum (Kelvin-Tait-Chetaev),
// as it is without the Coriolis force.
TEST(LumpedSpectrum, ModeNHasNMinusOneNegativeDirectionsInAndOutOfPlaneAndKtcHolds) {
  const shooting::ContinuumReference continuum;
  for (int n = 1; n <= 4; ++n) {
    const auto state = testing::lumped_state<3>(1.3 * continuum.critical_alpha(n), n, 100);
    const gyroscopic::GyroscopicSpectrum s = gyroscopic::gyroscopic_spectrum(state.model, state.q, {});
    ASSERT_TRUE(s.converged()) << s.detail;
    EXPECT_EQ(s.negative_in_plane, n - 1) << n;
    EXPECT_EQ(s.negative_out_of_plane, n - 1) << n;
    EXPECT_TRUE(s.symmetry_removed);
    for (bool coriolis : {true, false}) {
      gyroscopic::GyroscopicOptions damped;
      damped.damping = 0.5;
      damped.coriolis = coriolis;
      const gyroscopic::GyroscopicSpectrum d = gyroscopic::gyroscopic_spectrum(state.model, state.q, damped);
      ASSERT_TRUE(d.converged()) << d.detail;
      EXPECT_EQ(d.unstable_count, 2 * (n - 1)) << n << " coriolis " << coriolis;
    }
    gyroscopic::GyroscopicOptions without_g;
    without_g.coriolis = false;
    EXPECT_EQ(gyroscopic::gyroscopic_spectrum(state.model, state.q, without_g).unstable_count, 2 * (n - 1)) << n;
  }
}

}  // namespace
}  // namespace helicoseir::lumped
