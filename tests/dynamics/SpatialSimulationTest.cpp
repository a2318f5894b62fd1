#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ancf/StaticSolver.hpp"
#include "chain/PaperCases.hpp"
#include "dynamics/RotatingChain.hpp"
#include "dynamics/SpatialSimulation.hpp"

namespace helicoseir::dynamics {
namespace {

// Fewer elements than the paper's 32: the checks compare the time integration with the linear analysis of
// the same mesh, not with the continuum.
constexpr int kElements = 12;
constexpr double kEps = 1e-4;
const double kFlutterOmega = std::sqrt(20.0 * 9.81);  // alpha = 20: mode 2 flutters (gyroscopic spectrum)

SpatialSimulationOptions spatial(double omega, int mode, double damping, double duration, double eps,
                                 SpatialStart start = SpatialStart::OutOfPlane) {
  SpatialSimulationOptions o;
  o.run = paper_case(2);
  o.run.cable = chain::kPaperChain.properties(omega);
  o.run.mode = mode;
  o.run.elements = kElements;
  o.run.damping = damping;
  o.run.duration = duration;
  o.run.perturbation = eps;
  o.start = start;
  o.scheme = default_scheme(o.run, start);
  return o;
}

TEST(SpatialSimulation, OrbitDistanceIgnoresTheRotationAboutTheAxis) {
  const SpatialModel model(chain::kPaperChain.properties(12.0), kElements);
  const Vector q_eq = discrete_equilibrium(model, 2);
  // A finite rotation by 0.7 rad, through the generator J: R q = q + (1 - cos) J J q + sin J q.
  const Vector j = model.rotation_generator(q_eq);
  const Vector turned = q_eq + (1.0 - std::cos(0.7)) * model.rotation_generator(j) + std::sin(0.7) * j;
  EXPECT_LT(orbit_distance(model, turned, q_eq), 1e-14);
  const SpatialModel::Point end = model.free_end_position(free_end_aligned(model, turned));
  EXPECT_NEAR(end[1], model.free_end_position(q_eq)[1], 1e-14);
  EXPECT_NEAR(end[2], 0.0, 1e-14);
  // An axial shift by d of every position and slope x: the mass-weighted RMS of a uniform shift is d.
  Vector shifted = turned;
  const Vector y_slots = -model.rotation_generator(model.rotation_generator(Vector::Ones(model.dof())));
  const Vector x_slots = Vector::Ones(model.dof()) - y_slots;
  const Eigen::ArrayXd positions = model.position_coordinates();
  shifted += 1e-3 * (x_slots.array() * positions).matrix();
  // Only positions move (slopes untouched), the top is fixed: a shape whose RMS lies within 10% of d.
  EXPECT_NEAR(orbit_distance(model, shifted, q_eq), 1e-3, 1e-4);
}

TEST(SpatialSimulation, EnvelopeFitRecoversTheGrowthOfAnOscillation) {
  std::vector<double> t, a;
  for (int k = 0; k < 4000; ++k) {
    t.push_back(0.01 * k);
    a.push_back(1e-4 * std::exp(0.1372 * t.back()) * (1.5 + std::cos(9.06 * t.back())));
  }
  // The envelope through the maxima: exact but for the maxima's position between samples.
  EXPECT_NEAR(fit_envelope_growth_rate(t, a, 5e-4, 1e-2), 0.1372, 1e-3 * 0.1372);
}

// Issue 13: form 2 at omega = 12 rad/s (alpha = 14.68) has two negative stiffness directions (one in, one out
// of its plane) but the gyroscopic spectrum is stable. Undamped and displaced by 1e-4 l along the real part of
// its first gyroscopic eigenvector it stays within a few eps of its equilibrium for 100 of its slowest
// periods, and the energy is conserved; the same form in the plane runs away.
TEST(SpatialSimulation, GyroscopicallyStableFormStaysAndConservesEnergy) {
  SpatialSimulationOptions o = spatial(12.0, 2, 0.0, 0.01, kEps, SpatialStart::Eigenvector);
  const SpatialSimulation probe = simulate_in_space(o);
  ASSERT_EQ(probe.prediction.unstable_count, 0);
  EXPECT_EQ(probe.prediction.negative_stiffness, 2);
  // 100 periods (83.3 s), rounded up to the sample interval so that every sample is a step's end.
  o.run.duration = std::ceil(100.0 * 2.0 * M_PI / probe.prediction.slowest_frequency / 0.01) * 0.01;
  const SpatialSimulation r = simulate_in_space(o);
  EXPECT_NEAR(r.initial_distance, kEps, 1e-3 * kEps);
  // The real part of a complex mode at rest is two modes (lambda and its conjugate partner) that beat.
  EXPECT_LT(r.max_distance, 5.0 * kEps);
  EXPECT_EQ(r.final_mode, 2);
  EXPECT_LT(r.energy_drift, 1e-6);
  // The drift is far below even the perturbation's own energy (measured 2e-11 |E| against 1.2e-7 |E|).
  EXPECT_LT(r.energy_drift * std::abs(r.samples.front().energy), 1e-2 * std::abs(r.perturbation_energy));

  ChainSimulationOptions planar = o.run;
  planar.duration = 2.0;
  const ChainSimulation p = simulate_chain(planar);
  EXPECT_EQ(p.unstable_directions, 1);
  double largest = 0.0;
  for (const ChainSample& s : p.samples) largest = std::max(largest, std::abs(s.unstable_amplitude));
  EXPECT_GT(largest, 100.0 * kEps);
}

// Issue 13: form 2 at alpha = 20 flutters (the spectrum: Re 0.0439 sqrt(g/l), Im 2.89 sqrt(g/l)); the
// distance from the equilibrium grows at the predicted rate, fitted on the envelope from 5 eps to 1e-2 l.
TEST(SpatialSimulation, FlutterGrowsAtThePredictedRate) {
  const SpatialSimulation r = simulate_in_space(spatial(kFlutterOmega, 2, 0.0, 36.0, kEps));
  ASSERT_GT(r.prediction.frequency, 0.0);
  EXPECT_NEAR(r.prediction.growth_rate / std::sqrt(9.81), 0.0439, 5e-4);
  EXPECT_NEAR(r.prediction.frequency / std::sqrt(9.81), 2.89, 0.01);
  ASSERT_TRUE(std::isfinite(r.growth_rate_measured));
  EXPECT_NEAR(r.growth_rate_measured, r.growth_rate_predicted, 0.05 * r.growth_rate_predicted);
  // The midpoint rule's energy error grows with the amplitude of the flutter (1e-5 of |E| at 0.01 s steps,
  // below 1e-6 at 0.005 s): it is the step's, not a drift of the scheme.
  SpatialSimulationOptions o = spatial(kFlutterOmega, 2, 0.0, 36.0, kEps);
  o.midpoint_steps_per_sample = 2;
  EXPECT_LT(simulate_in_space(o).energy_drift, 1e-6);
}

// Kelvin-Tait-Chetaev: a small damping (0.1 1/s) turns the stabilized form 2 unstable, at the rate of the
// damped linear problem.
TEST(SpatialSimulation, SmallDampingDrivesTheStabilizedFormAwayAtTheDampedRate) {
  const SpatialSimulation r = simulate_in_space(spatial(12.0, 2, 0.1, 55.0, kEps));
  EXPECT_EQ(r.scheme, Scheme::Midpoint);
  ASSERT_TRUE(std::isfinite(r.growth_rate_predicted));
  ASSERT_TRUE(std::isfinite(r.growth_rate_measured));
  EXPECT_NEAR(r.growth_rate_measured, r.growth_rate_predicted, 0.1 * r.growth_rate_predicted);
  EXPECT_TRUE(std::isnan(r.handover_time));  // 55 s end before the nonlinear runaway
}

// Beyond the linear regime the weakly damped drift becomes the runaway's whip, which the midpoint rule does
// not follow (Newton fails at its step): the run hands over to the dissipative scheme and ends in the first
// form (exit 0), not in a failure. A small case: 8 elements, gamma = 1 1/s (still midpoint), eps = 1e-3.
TEST(SpatialSimulation, WeaklyDampedRunawayHandsOverAndReachesTheFirstForm) {
  SpatialSimulationOptions o = spatial(12.0, 2, 1.0, 15.0, 1e-3);
  o.run.elements = 8;
  const SpatialSimulation r = simulate_in_space(o);
  EXPECT_EQ(r.scheme, Scheme::Midpoint);
  ASSERT_TRUE(std::isfinite(r.handover_time));
  // The growth was measured on the midpoint part: the distance left the fit window before the handover.
  const auto left = std::find_if(r.samples.begin(), r.samples.end(),
                                 [&](const SpatialSample& s) { return s.distance > r.fit_upper; });
  ASSERT_NE(left, r.samples.end());
  EXPECT_LT(left->t, r.handover_time);
  EXPECT_NEAR(r.growth_rate_measured, r.growth_rate_predicted, 0.1 * r.growth_rate_predicted);
  EXPECT_EQ(r.final_mode, 1);
  EXPECT_NEAR(r.y_free_final, r.y_free_mode1, 1e-4 * r.y_free_mode1);
  EXPECT_NEAR(r.samples.back().t, 15.0, 1e-12);
}

// The paper's damping (10 1/s): forms 2 and 3 started at rest run away to the first form in space too.
class DampedInSpace : public ::testing::TestWithParam<int> {};

TEST_P(DampedInSpace, RunsAwayToTheFirstForm) {
  const int mode = GetParam();
  const SpatialSimulation r =
      simulate_in_space(spatial(mode == 2 ? 12.0 : 20.0, mode, 10.0, 8.0, 0.0, SpatialStart::Rest));
  EXPECT_EQ(r.scheme, Scheme::GeneralizedAlpha);
  EXPECT_EQ(r.final_mode, 1);
  EXPECT_NEAR(r.y_free_final, r.y_free_mode1, 1e-4 * r.y_free_mode1);
  EXPECT_GT(r.max_out_of_plane, 0.1);  // it leaves the plane on the way: the Coriolis forces
  if (mode == 2) {
    EXPECT_NEAR(r.growth_rate_measured, r.growth_rate_predicted, 0.05 * r.growth_rate_predicted);
  }
}

INSTANTIATE_TEST_SUITE_P(SecondAndThirdForm, DampedInSpace, ::testing::Values(2, 3));

// The midpoint rule converges at second order: the free end after 3 s of the flutter start, displaced by
// 1e-3 l, with steps of 0.01, 0.005 and 0.0025 s; observed order log2(|e_h - e_h/2| / |e_h/2 - e_h/4|).
TEST(SpatialSimulation, TrajectoryConvergesAtSecondOrderUnderStepRefinement) {
  std::vector<SpatialModel::Point> ends;
  for (int per_sample : {1, 2, 4}) {
    SpatialSimulationOptions o = spatial(kFlutterOmega, 2, 0.0, 3.0, 1e-3);
    o.midpoint_steps_per_sample = per_sample;
    const SpatialSimulation r = simulate_in_space(o);
    ends.push_back(r.model->free_end_position(r.configurations.back().q));
  }
  const double order = std::log2((ends[0] - ends[1]).norm() / (ends[1] - ends[2]).norm());
  EXPECT_NEAR(order, 2.0, 0.2) << (ends[0] - ends[1]).norm() << ", " << (ends[1] - ends[2]).norm();
}

}  // namespace
}  // namespace helicoseir::dynamics
