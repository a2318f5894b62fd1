// The bounds that keep a simulation finite (issue 15, item 11): the work estimated before a run, the
// thinning of the kept configurations and the hard step cap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/Errors.hpp"
#include "dynamics/Simulation.hpp"

namespace helicoseir::dynamics {
namespace {

constexpr int kElements = 20;  // as in RotatingChainTest: enough for the statics of form 2

TEST(ThinningStride, KeepsAtMostTheLimitWithTheSmallestStride) {
  EXPECT_EQ(thinning_stride(301, 1.0, 1515), 1u);
  EXPECT_EQ(thinning_stride(10001, 1.0, 1515), 7u);  // 10001 / 1515 = 6.6
  EXPECT_EQ(thinned_count(10001, 7), 1429u);
  EXPECT_EQ(thinned_count(301, 1), 301u);
  EXPECT_EQ(thinned_count(0, 3), 0u);
  for (std::size_t count : {1u, 2u, 3u, 100u, 101u, 1001u, 100001u}) {
    for (std::size_t limit : {1u, 2u, 7u, 201u, 1515u}) {
      const std::size_t stride = thinning_stride(count, 1.0, limit);
      EXPECT_LE(thinned_count(count, stride), limit) << count << " items, limit " << limit;
      // The smallest such stride: one less keeps too many.
      if (stride > 1) {
        EXPECT_GT(thinned_count(count, stride - 1), limit) << count << " items, limit " << limit;
      }
    }
  }
}

TEST(ThinningStride, RoundsTheWantedStrideAndClampsHugeOnesToOneItem) {
  EXPECT_EQ(thinning_stride(301, 0.05 / 0.01, 201), 5u);  // 5.000000000000001: the default frames
  EXPECT_EQ(thinning_stride(301, 0.3, 1515), 1u);
  EXPECT_EQ(thinning_stride(301, 0.3, 201), 2u);  // the limit wins over the wanted stride
  EXPECT_EQ(thinning_stride(301, 1e300, 201), 301u);  // --frame-interval 1e300 overflowed the cast before
  EXPECT_EQ(thinned_count(301, thinning_stride(301, 1e300, 201)), 1u);
  EXPECT_EQ(thinning_stride(301, std::numeric_limits<double>::infinity(), 201), 301u);
  EXPECT_EQ(thinning_stride(301, 1.0, std::numeric_limits<std::size_t>::max()), 1u);
  EXPECT_EQ(thinning_stride(0, 5.0, 10), 1u);
}

TEST(WorkEstimate, PaperCaseNeedsNoThinning) {
  ChainSimulationOptions o = paper_case(2);  // 3 s, 32 elements, samples every 0.01 s, largest step 0.02 s
  const WorkEstimate w = estimate_work(o);
  EXPECT_EQ(w.samples, 301u);
  EXPECT_EQ(w.minimal_steps, 150);
  EXPECT_EQ(w.step_cap, 70'000);  // 10000 + 20000 * 3, below 1e7 / 32
  EXPECT_EQ(w.max_configurations, 1515u);  // 50000 nodes / 33
  EXPECT_EQ(w.configuration_stride, 1u);
  EXPECT_EQ(w.configurations, 301u);
  EXPECT_TRUE(w.affordable);
}

TEST(WorkEstimate, LongAndLargeRunsAreThinnedCappedOrRefused) {
  ChainSimulationOptions o = paper_case(2);
  o.duration = 1000.0;
  WorkEstimate w = estimate_work(o);
  EXPECT_EQ(w.samples, 100'001u);
  EXPECT_EQ(w.minimal_steps, 50'000);
  EXPECT_EQ(w.step_cap, 312'500);  // 1e7 / 32 elements
  EXPECT_EQ(w.configuration_stride, 67u);
  EXPECT_LE(w.configurations, w.max_configurations);
  EXPECT_TRUE(w.affordable);

  o.elements = 2000;  // 50000 steps x 2000 elements > 5e6
  w = estimate_work(o);
  EXPECT_FALSE(w.affordable);
  EXPECT_EQ(w.max_configurations, 24u);
  EXPECT_THROW(validate(o), InputError);

  o.duration = 1e300;  // clamped before every cast
  o.elements = 32;
  w = estimate_work(o);
  EXPECT_FALSE(w.affordable);
  EXPECT_LE(w.configurations, w.max_configurations);
  EXPECT_THROW(validate(o), InputError);
}

TEST(WorkEstimate, DurationsBelowTheSmallestStepAreRefused) {
  ChainSimulationOptions o = paper_case(2);
  o.sample_interval = 1e-300;
  for (double duration : {1e-300, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    o.duration = duration;
    EXPECT_THROW(validate(o), InputError) << duration;
  }
}

TEST(Simulation, ADurationOfTheSmallestStepIntegratesWithoutNaN) {
  // --time 1e-300 gave a NaN in Newton: one step of 2.5e-301. The shortest valid run is one smallest step.
  ChainSimulationOptions o = paper_case(2);
  o.elements = kElements;
  o.duration = o.control.min_step;
  o.sample_interval = o.duration;
  const ChainSimulation r = simulate_chain(o);
  EXPECT_EQ(r.stats.steps, 1);
  EXPECT_EQ(r.final_mode, 2);
  EXPECT_TRUE(std::isfinite(r.y_free_final));
  // The start is at rest: in 1e-10 s the free end moves by far less than 1e-12 l.
  EXPECT_NEAR(r.y_free_final, r.samples.front().y_free, 1e-12);
}

TEST(Simulation, StopsAtTheStepCapWithAConvergenceError) {
  ChainSimulationOptions o = paper_case(2);
  o.elements = kElements;
  o.duration = 3.0;  // 484 steps on 32 elements
  o.limits.base_steps = 50;
  o.limits.steps_per_time = 0.0;
  ASSERT_EQ(estimate_work(o).step_cap, 50);
  long last_progress = 0;
  EXPECT_THROW(simulate_chain(o, [&](double, long steps) { last_progress = steps; }), ConvergenceError);
  // Progress came every kProgressSteps steps up to the cap, and no further.
  EXPECT_EQ(last_progress, 40);
}

TEST(Simulation, KeepsEveryStrideThConfigurationAsEstimated) {
  ChainSimulationOptions o = paper_case(2);
  o.elements = kElements;
  o.duration = 1.0;                                     // 101 samples
  o.limits.max_configuration_nodes = 50.0 * (kElements + 1);  // at most 50 configurations
  const WorkEstimate w = estimate_work(o);
  ASSERT_EQ(w.configuration_stride, 3u);
  const ChainSimulation r = simulate_chain(o);
  ASSERT_EQ(r.samples.size(), w.samples);
  ASSERT_EQ(r.configurations.size(), w.configurations);
  EXPECT_EQ(r.configurations.size(), 34u);
  EXPECT_EQ(r.configuration_stride, 3u);
  for (std::size_t k = 0; k < r.configurations.size(); ++k) {
    EXPECT_EQ(r.configurations[k].t, r.samples[3 * k].t);
    EXPECT_EQ(r.configurations[k].q.size(), r.start_equilibrium.size());
  }
}

}  // namespace
}  // namespace helicoseir::dynamics
