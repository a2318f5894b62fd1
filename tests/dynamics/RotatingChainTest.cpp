#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>

#include "ancf/EquilibriumStability.hpp"
#include "ancf/ModalStability.hpp"
#include "ancf/StaticSolver.hpp"
#include "dynamics/GeneralizedAlpha.hpp"
#include "dynamics/RotatingChain.hpp"
#include "chain/PaperCases.hpp"
#include "dynamics/Simulation.hpp"

namespace helicoseir::dynamics {
namespace {

// Fewer than the presets' 32, still enough for the statics of forms 1 to 3 at alpha = 40.8 and for the
// runaway checks (the tests care about the time integration, not about mesh convergence).
constexpr int kElements = 20;

TEST(GrowthRate, FitRecoversAnExponentialAndPredictionSolvesTheCharacteristicEquation) {
  std::vector<double> t, a;
  for (int k = 0; k < 400; ++k) {
    t.push_back(0.01 * k);
    a.push_back(-1e-6 * std::exp(3.7 * t.back()));
  }
  EXPECT_NEAR(fit_growth_rate(t, a, 1e-4, 1e-2), 3.7, 1e-10);
  EXPECT_TRUE(std::isnan(fit_growth_rate(t, a, 1e-2, 1e-2)));
  for (double lambda : {-115.5, -1.0, -400.0}) {
    const double sigma = predicted_growth_rate(lambda, 10.0);
    EXPECT_GT(sigma, 0.0);
    EXPECT_NEAR(sigma * sigma + 10.0 * sigma + lambda, 0.0, 1e-10 * std::abs(lambda));
  }
}

TEST(RotatingChain, ShapeModeCountsTheFormsOfTheStatics) {
  const ancf::CableModel<2> model(chain::kPaperChain.properties(20.0), kElements);
  for (int mode : {1, 2, 3}) EXPECT_EQ(shape_mode(model, discrete_equilibrium(model, mode)), mode);
}

TEST(RotatingChain, UndampedEnergyIsConserved) {
  // A softer chain (EA / (mu g l) = 1.3e3) so that the trapezoidal limit rho = 1, which keeps every axial
  // vibration, can resolve them in a short test; conservation does not depend on EA.
  chain::ChainProperties p = chain::kPaperChain.properties(12.0);
  p.axial_stiffness *= 1e-2;
  const ancf::CableModel<2> model(p, 10);
  const RotatingChain system(model, 0.0);
  const Vector q_eq = discrete_equilibrium(model, 1);
  // A lateral swing about the first form along its lowest eigenvector, 2 cm at the largest.
  const auto modal = ancf::modal_analysis(model.tangent_stiffness(q_eq), model.mass(), -(144.0 + 9.81));
  Vector shape = modal.eigenvectors.col(0);
  shape *= 0.02 / shape.lpNorm<Eigen::Infinity>();
  GeneralizedAlpha stepper(system, {.rho_infinity = 1.0, .newton_tolerance = 1e-12});
  State s = stepper.initial_state(0.0, q_eq + shape, Vector::Zero(model.dof()));
  const double e0 = total_energy(system, s);
  const double swing = e0 - model.potential_energy(q_eq);  // energy of the motion about the equilibrium
  double worst = 0.0;
  integrate_fixed(stepper, s, 0.25, 500,
                  [&](const State& x) { worst = std::max(worst, std::abs(total_energy(system, x) - e0)); });
  ASSERT_GT(swing, 0.0);
  // Trapezoidal limit: bounded O(h^2) energy error; stated tolerance 1e-3 of the swing's energy.
  EXPECT_LT(worst, 1e-3 * swing) << "swing energy " << swing << ", worst error " << worst;
}

TEST(RotatingChain, StaysAtTheFirstFormEquilibrium) {
  const ancf::CableModel<2> model(chain::kPaperChain.properties(12.0), kElements);
  const RotatingChain system(model, 10.0);
  const Vector q_eq = discrete_equilibrium(model, 1);
  GeneralizedAlpha stepper(system, {.rho_infinity = 0.3, .newton_tolerance = 1e-10});
  State s = stepper.initial_state(0.0, q_eq, Vector::Zero(model.dof()));
  double drift = 0.0;
  integrate_adaptive(stepper, s, 2.0, {.initial_step = 1e-3, .max_step = 0.02, .relative_tolerance = 1e-4},
                     [&](const State& x) { drift = std::max(drift, (x.q - q_eq).lpNorm<Eigen::Infinity>()); });
  // The static residual is 1e-10 relative: the chain may move by no more than that order, in m.
  EXPECT_LT(drift, 1e-8);
}

// One run per paper case, shared by the checks on it (ctest runs each check in its own process, so a run
// is made only for the case asked for).
const ChainSimulation& paper_run(int mode) {
  static std::map<int, ChainSimulation> runs;
  auto found = runs.find(mode);
  if (found == runs.end()) {
    ChainSimulationOptions o = paper_case(mode);
    o.elements = kElements;
    // Long enough for the decay towards the first form to bring y_free within 1e-5 (measured 2e-6, 4e-8).
    o.duration = mode == 2 ? 4.0 : 3.0;
    found = runs.emplace(mode, simulate_chain(o)).first;
  }
  return found->second;
}

class PaperCase : public ::testing::TestWithParam<int> {};

TEST_P(PaperCase, RunsAwayToTheFirstForm) {
  const ChainSimulation& r = paper_run(GetParam());
  EXPECT_EQ(r.unstable_directions, GetParam() - 1);
  EXPECT_EQ(r.final_mode, 1);
  EXPECT_NEAR(std::abs(r.y_free_final), r.y_free_mode1, 1e-4 * r.y_free_mode1);
}

TEST_P(PaperCase, EarlyGrowthMatchesTheLinearPrediction) {
  const ChainSimulation& r = paper_run(GetParam());
  ASSERT_TRUE(std::isfinite(r.growth_rate_measured));
  EXPECT_NEAR(r.growth_rate_measured, r.growth_rate_predicted, 0.05 * r.growth_rate_predicted);
}

TEST_P(PaperCase, DampedEnergyDecreasesMonotonically) {
  const ChainSimulation& r = paper_run(GetParam());
  double largest_increase = -1.0;
  const double scale = std::abs(r.samples.front().energy);
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    largest_increase = std::max(largest_increase, r.samples[k].energy - r.samples[k - 1].energy);
  }
  // Rayleigh damping removes gamma v^T M v >= 0, which vanishes at the start (v = 0): there the sampled
  // energy may tick up by the integration and interpolation error, stated bound 1e-7 of |E(0)|.
  EXPECT_LT(largest_increase, 1e-7 * scale);
  EXPECT_LT(r.samples.back().energy, r.samples.front().energy);
}

INSTANTIATE_TEST_SUITE_P(SecondAndThirdForm, PaperCase, ::testing::Values(2, 3));

// perturbation = 0: the run starts exactly at the discrete equilibrium (the first configuration is its
// coordinates bit for bit, the first sample has no unstable amplitude), and the unstable form 2 (growth rate
// about 7 1/s) stays there to round-off for 0.5 s: within 1e-9 l, where round-off of 1e-13 could grow e^3.5-fold.
// The paper's start (no perturbation) is the shooting shape, off the discrete equilibrium by the
// discretization error: its first amplitude is not zero.
TEST(ChainSimulationStart, ZeroPerturbationStartsExactlyAtTheDiscreteEquilibrium) {
  ChainSimulationOptions o = paper_case(2);
  o.elements = 8;
  o.duration = 0.5;
  o.perturbation = 0.0;
  const ChainSimulation r = simulate_chain(o);
  ASSERT_FALSE(r.configurations.empty());
  EXPECT_EQ(r.configurations.front().t, 0.0);
  EXPECT_TRUE(r.configurations.front().q == r.start_equilibrium);
  EXPECT_EQ(r.samples.front().unstable_amplitude, 0.0);
  EXPECT_DOUBLE_EQ(r.samples.front().y_free, r.model->free_end_position(r.start_equilibrium)[1]);
  double drift = 0.0;
  for (const ChainSample& s : r.samples) drift = std::max(drift, std::abs(s.unstable_amplitude));
  EXPECT_LT(drift, 1e-9);
  EXPECT_LT(std::abs(r.samples.back().y_free - r.samples.front().y_free), 1e-9);
  EXPECT_EQ(r.final_mode, 2);

  o.perturbation.reset();
  o.duration = 0.05;
  const ChainSimulation paper = simulate_chain(o);
  EXPECT_GT(std::abs(paper.samples.front().unstable_amplitude), 1e-9);
  EXPECT_FALSE(paper.configurations.front().q == paper.start_equilibrium);
}

// The Coriolis force in space. Below alpha_1 the hanging chain's small lateral motion is, in the inertial
// frame, that of a chain at rest: u = y + i z obeys a real, isotropic equation with frequencies W_k. Seen
// from the rotating frame it is w = exp(-i omega t) u. Started in the rotating frame at rest from the
// lowest lateral mode's shape, the inertial start velocity is i omega u, so only that mode moves:
//   w(t) = a exp(-i omega t) (cos W t + i (omega / W) sin W t),   W^2 = lambda_1 + omega^2,
// with lambda_1 the rotating-frame eigenvalue of K v = lambda M v. Without Coriolis forces z would stay 0;
// with the wrong sign the displacement would turn the other way.
TEST(RotatingChain, CoriolisForcesTurnTheHangingChainsOscillationAgainstTheRotation) {
  ancf::AnalysisOptions options;
  options.elements = 16;
  options.axial_stiffness = 1e4;
  const double alpha = 0.5;  // below alpha_1 = 1.446: the vertical state is stable
  const ancf::CableModel<2> planar = ancf::make_model(alpha, options);
  const ancf::CableModel<3> spatial = ancf::make_model<3>(alpha, options);
  const ancf::EquilibriumStability vertical = ancf::analyze_vertical(planar, options);
  const double lambda = vertical.modal.eigenvalues.front();
  const Eigen::VectorXd v2 = vertical.modal.eigenvectors.col(0);
  Eigen::VectorXd mode = Eigen::VectorXd::Zero(spatial.dof());  // embedded in space, along y
  for (int block = 0; block < v2.size() / 2; ++block) mode.segment<2>(3 * block) = v2.segment<2>(2 * block);
  const Eigen::VectorXd turned = spatial.rotation_generator(mode);  // the same shape along z
  const Eigen::VectorXd rest = ancf::solve_static(spatial, spatial.vertical_state()).q;

  const double a = 1e-4, omega = std::sqrt(alpha), w = std::sqrt(lambda + alpha);
  const RotatingChain<ancf::CableModel<3>> system(spatial, 0.0);
  GeneralizedAlpha stepper(system, {.rho_infinity = 1.0, .newton_tolerance = 1e-13});
  State state = stepper.initial_state(0.0, rest + a * mode, Eigen::VectorXd::Zero(spatial.dof()));
  const double h = 2e-3;  // the step's error, O(h^2), is about 2e-6 a at t = 5; the tolerance is 2e-5 a
  for (int step = 1; step <= 2500; ++step) {
    State next;
    ASSERT_TRUE(stepper.step(state, h, next).converged);
    state = next;
    if (step % 500 != 0) continue;
    const Eigen::VectorXd m_displacement = spatial.mass() * (state.q - rest);
    const std::complex<double> measured(mode.dot(m_displacement), turned.dot(m_displacement));
    const double t = state.t;
    const std::complex<double> expected =
        a * std::exp(std::complex<double>(0.0, -omega * t)) *
        std::complex<double>(std::cos(w * t), omega / w * std::sin(w * t));
    EXPECT_LT(std::abs(measured - expected), 2e-5 * a) << "t = " << t << ": " << measured << " vs " << expected;
  }
}

}  // namespace
}  // namespace helicoseir::dynamics
