#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TestSystems.hpp"
#include "common/Errors.hpp"
#include "dynamics/Integrator.hpp"

namespace helicoseir::dynamics {
namespace {

using testing::damped_oscillator;
using testing::LinearSystem;
using testing::Pendulum;

LinearSystem oscillator(double w, double gamma) {
  return LinearSystem(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Constant(1, 1, w * w), gamma);
}

double fixed_step_error(const MechanicalSystem& system, double rho, long steps, double t_end, double w,
                        double gamma) {
  GeneralizedAlpha stepper(system, {.rho_infinity = rho});
  State s = stepper.initial_state(0.0, Vector::Constant(1, 1.0), Vector::Zero(1));
  integrate_fixed(stepper, s, t_end, steps);
  return std::abs(s.q[0] - damped_oscillator(t_end, w, gamma, 1.0));
}

TEST(GeneralizedAlpha, ParametersAreSecondOrderWithTheRequestedSpectralRadius) {
  const LinearSystem system = oscillator(1.0, 0.0);
  for (double rho : {0.0, 0.5, 0.8, 1.0}) {
    const GeneralizedAlpha g(system, {.rho_infinity = rho});
    // Second order requires gamma = 1/2 - alpha_m + alpha_f (Chung & Hulbert).
    EXPECT_NEAR(g.gamma(), 0.5 - g.alpha_m() + g.alpha_f(), 1e-15);
    // The amplification matrix for h w -> infinity has eigenvalues -rho (double) and
    // -alpha_f/(1 - alpha_f) and alpha_m/(alpha_m - 1); the largest modulus is rho.
    EXPECT_NEAR(g.alpha_f() / (1.0 - g.alpha_f()), rho, 1e-14);
  }
  EXPECT_THROW(GeneralizedAlpha(system, {.rho_infinity = 1.5}), InputError);
}

TEST(GeneralizedAlpha, DampedOscillatorConvergesAtSecondOrder) {
  const double w = 2.0 * std::numbers::pi, gamma = 0.8, t_end = 2.0;
  const LinearSystem system = oscillator(w, gamma);
  for (double rho : {0.5, 1.0}) {
    double previous = fixed_step_error(system, rho, 400, t_end, w, gamma);
    for (long steps : {800L, 1600L, 3200L}) {
      const double error = fixed_step_error(system, rho, steps, t_end, w, gamma);
      const double order = std::log2(previous / error);
      EXPECT_NEAR(order, 2.0, 0.1) << "rho " << rho << " steps " << steps;
      previous = error;
    }
    EXPECT_LT(previous, 1e-4);
  }
}

TEST(GeneralizedAlpha, AdaptiveStepMeetsTheToleranceOnTheOscillator) {
  const double w = 3.0, gamma = 0.5, t_end = 10.0;
  const LinearSystem system = oscillator(w, gamma);
  double previous_error = 1.0;
  long previous_steps = 0;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    GeneralizedAlpha stepper(system, {.rho_infinity = 0.8});
    State s = stepper.initial_state(0.0, Vector::Constant(1, 1.0), Vector::Zero(1));
    double max_error = 0.0;
    const IntegrationStats stats =
        integrate_adaptive(stepper, s, t_end, {.relative_tolerance = rtol, .absolute_tolerance = rtol},
                           [&](const State& x) {
                             max_error = std::max(max_error, std::abs(x.q[0] - damped_oscillator(x.t, w, gamma, 1.0)));
                           });
    EXPECT_DOUBLE_EQ(s.t, t_end);
    // Global error: local tolerance times the number of oscillation periods, with a safety factor.
    EXPECT_LT(max_error, 100.0 * rtol * t_end * w) << "rtol " << rtol;
    EXPECT_LT(max_error, previous_error);
    EXPECT_GT(stats.steps, previous_steps);
    previous_error = max_error;
    previous_steps = stats.steps;
  }
}

TEST(GeneralizedAlpha, UndampedPendulumConservesEnergyWithoutDrift) {
  const double w = 2.0;
  const Pendulum system(w, 0.0);
  // Trapezoidal limit (rho = 1): no algorithmic dissipation. Swing of 2 rad (period about 4.2 at this amplitude), about 10 periods: the energy
  // error must stay bounded (no drift) and shrink like h^2 ~ rtol^(2/3) as the tolerance is tightened.
  // Largest relative energy error before and after t_split, integrating to t_end.
  const auto worst_errors = [&](double rtol, double t_split, double t_end) {
    GeneralizedAlpha stepper(system, {.rho_infinity = 1.0});
    State s = stepper.initial_state(0.0, Vector::Constant(1, 2.0), Vector::Zero(1));
    const double e0 = total_energy(system, s);
    std::pair<double, double> worst{0.0, 0.0};
    const StepControl control{.relative_tolerance = rtol, .absolute_tolerance = rtol};
    integrate_adaptive(stepper, s, t_end, control, [&](const State& x) {
      double& w = x.t < t_split ? worst.first : worst.second;
      w = std::max(w, std::abs(total_energy(system, x) - e0) / e0);
    });
    return worst;
  };
  const auto [early, late] = worst_errors(1e-7, 8.0, 42.0);
  EXPECT_LT(early, 3e-5);
  EXPECT_LT(late, 1.2 * early);
  const double tight = worst_errors(1e-9, 8.0, 8.0).first;
  EXPECT_NEAR(std::log10(early / tight), 2.0 * 2.0 / 3.0, 0.2);
}

TEST(GeneralizedAlpha, DampedPendulumLosesEnergyMonotonically) {
  const double gamma = 0.3, rtol = 1e-6;
  const Pendulum system(2.0, gamma);
  GeneralizedAlpha stepper(system, {.rho_infinity = 0.6});
  State s = stepper.initial_state(0.0, Vector::Constant(1, 2.5), Vector::Zero(1));
  double last = total_energy(system, s);
  const double e0 = last;
  double largest_increase = 0.0;
  integrate_adaptive(stepper, s, 20.0, {.relative_tolerance = rtol}, [&](const State& x) {
    const double e = total_energy(system, x);
    largest_increase = std::max(largest_increase, e - last);
    last = e;
  });
  // E' = -gamma v^2 <= 0 vanishes at the turning points, where the discrete energy may tick up by the local
  // error: non-increasing up to rtol * E0 per step.
  EXPECT_LT(largest_increase, rtol * e0);
  // E' = -gamma v^2 >= -2 gamma E bounds the decay from below; the swing must have lost most of its energy.
  EXPECT_LT(last, 0.1 * e0);
  EXPECT_GT(last, e0 * std::exp(-2.0 * gamma * 20.0));
}

TEST(GeneralizedAlpha, DissipatesAnUnresolvedStiffModeAndKeepsTheSlowOne) {
  // Two modes, frequencies 1 and 1e4, mixed by a rotation so that both coordinates carry both; a fixed
  // step far too long for the stiff mode, as the chain's steps are for its axial vibrations.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Eigen::Matrix2d rotation;
  rotation << c, -s, s, c;
  const Eigen::Matrix2d k = rotation * Eigen::Vector2d(1.0, 1e8).asDiagonal() * rotation.transpose();
  const LinearSystem system(Eigen::MatrixXd::Identity(2, 2), k, 0.0);
  GeneralizedAlpha stepper(system, {.rho_infinity = 0.3});
  const Eigen::Vector2d modal0(1.0, 1e-3);  // slow amplitude 1, stiff amplitude 1e-3
  State x = stepper.initial_state(0.0, rotation * modal0, Vector::Zero(2));
  const double t_end = 5.0;
  const IntegrationStats stats =
      integrate_fixed(stepper, x, t_end, 2000);  // h = 2.5e-3: w h = 25 for the stiff mode
  const Eigen::Vector2d modal = rotation.transpose() * x.q;
  // Slow mode: second-order phase error (w h)^2 t / 12 ~ 3e-6 per unit amplitude.
  EXPECT_NEAR(modal[0], std::cos(t_end), 1e-4);
  // Stiff mode: damped by at least rho^n with n = 2000 steps.
  EXPECT_LT(std::abs(modal[1]), 1e-12);
  EXPECT_EQ(stats.steps, 2000);
}

TEST(UniformSampler, InterpolatesBetweenStepsAtTheRequestedTimes) {
  const double w = 1.5;
  const LinearSystem system = oscillator(w, 0.0);
  GeneralizedAlpha stepper(system, {.rho_infinity = 1.0});
  State s = stepper.initial_state(0.0, Vector::Constant(1, 1.0), Vector::Zero(1));
  std::vector<State> samples;
  double node_error = 0.0;
  UniformSampler sampler(0.0, 0.1, [&](const State& x) { samples.push_back(x); });
  integrate_adaptive(stepper, s, 3.0, {.relative_tolerance = 1e-8, .absolute_tolerance = 1e-8}, [&](const State& x) {
    node_error = std::max(node_error, std::abs(x.q[0] - std::cos(w * x.t)));
    sampler(x);
  });
  ASSERT_EQ(samples.size(), 31u);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_NEAR(samples[k].t, 0.1 * static_cast<double>(k), 1e-12);
    // Cubic Hermite between steps of ~5e-3 adds an O(h^4) ~ 1e-9 error to that of the steps themselves.
    EXPECT_NEAR(samples[k].q[0], std::cos(w * samples[k].t), 2.0 * node_error + 1e-8);
    EXPECT_NEAR(samples[k].v[0], -w * std::sin(w * samples[k].t), 1e-3);
  }
}

TEST(GeneralizedAlpha, ReportsConvergenceFailureWithADiagnosis) {
  const Pendulum system(1.0, 0.0);
  GeneralizedAlpha stepper(system, {.rho_infinity = 0.6, .max_newton_iterations = 1});
  State s = stepper.initial_state(0.0, Vector::Constant(1, 3.0), Vector::Zero(1));
  try {
    integrate_adaptive(stepper, s, 1.0, {.initial_step = 0.5, .min_step = 0.1});
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("Newton"), std::string::npos) << e.what();
  }
}

// A failed fixed step either throws or, asked to stop, leaves the last accepted state and says so.
TEST(GeneralizedAlpha, FixedStepsStopAtTheFirstFailedStepWhenAsked) {
  const Pendulum system(1.0, 0.0);
  GeneralizedAlpha stepper(system, {.rho_infinity = 1.0, .max_newton_iterations = 2});
  // 1/64 s steps converge in two iterations near the bottom; the pendulum from 3 rad cannot at 1/4 s.
  State s = stepper.initial_state(0.0, Vector::Constant(1, 0.1), Vector::Zero(1));
  EXPECT_TRUE(integrate_fixed(stepper, s, 0.25, 16, {}, NewtonFailure::Stop).completed);
  State far = stepper.initial_state(0.0, Vector::Constant(1, 3.0), Vector::Zero(1));
  const IntegrationStats stopped = integrate_fixed(stepper, far, 1.0, 4, {}, NewtonFailure::Stop);
  EXPECT_FALSE(stopped.completed);
  EXPECT_EQ(stopped.steps, 0);
  EXPECT_EQ(stopped.rejected_steps, 1);
  EXPECT_EQ(far.t, 0.0);
  EXPECT_EQ(far.q[0], 3.0);
  State again = stepper.initial_state(0.0, Vector::Constant(1, 3.0), Vector::Zero(1));
  EXPECT_THROW(integrate_fixed(stepper, again, 1.0, 4), ConvergenceError);
}

}  // namespace
}  // namespace helicoseir::dynamics
