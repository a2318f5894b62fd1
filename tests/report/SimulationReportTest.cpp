#include "report/SimulationReport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

namespace helicoseir::report {
namespace {

constexpr double kSampleInterval = 0.01;

// A run of `samples` sample times, the configuration of every `stride`-th kept (no model: the tests below
// draw no chain).
dynamics::ChainSimulation run_of(std::size_t samples, std::size_t stride) {
  dynamics::ChainSimulation r;
  r.configuration_stride = stride;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = kSampleInterval * static_cast<double>(i);
    r.samples.push_back({.t = t, .energy = -1.0, .x_free = 0.9, .y_free = 0.1 * t, .unstable_amplitude = 1e-3});
    if (i % stride == 0) r.configurations.push_back({t, Eigen::VectorXd::Zero(4)});
  }
  r.y_free_mode1 = 0.5;
  r.y_free_final = -0.5;
  return r;
}

std::size_t line_count(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(HistoryCsv, OneRowPerSample) {
  const std::string csv = history_csv(run_of(301, 1));
  EXPECT_EQ(line_count(csv), 1u + 301u);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t_s,x_free_m,y_free_m,energy_J,unstable_amplitude");
}

TEST(Thin, EveryFifthConfigurationForFramesFiveSamplesApart) {
  const Thinned t = thin(run_of(301, 1), kSampleInterval, "frames.png", 0.05, 201);
  EXPECT_EQ(t.every, 5u);
  EXPECT_EQ(t.frames, 61u);  // 0, 0.05, ..., 3 s
  EXPECT_NEAR(t.interval, 0.05, 1e-15);
  EXPECT_TRUE(t.note.empty());
}

TEST(Thin, TheLimitThinsFurtherAndSaysSo) {
  const dynamics::ChainSimulation r = run_of(1001, 2);  // 501 configurations kept, 0.02 s apart
  const Thinned t = thin(r, kSampleInterval, "frames.png", 0.05, 51);
  EXPECT_LE(t.frames, 51u);
  EXPECT_EQ(t.frames, dynamics::thinned_count(r.configurations.size(), t.every));
  EXPECT_GT(t.interval, 0.05);
  EXPECT_NE(t.note.find("frames.png shows " + std::to_string(t.frames) + " positions"), std::string::npos) << t.note;
  EXPECT_NE(t.note.find("the limit is 51 positions"), std::string::npos) << t.note;
}

TEST(SimulationSummary, DescribesTheRunAsItWasAsked) {
  const dynamics::ChainSimulationOptions run = paper_simulation(chain::kPaperCases[0], 3.0);
  const auto j = simulation_summary(run, run_of(301, 1));
  EXPECT_EQ(j["start_mode"], 2);
  EXPECT_EQ(j["elements"], run.elements);
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(j["omega_rad_s"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(j["y_free_relative_difference"].get<double>(), 0.0);
  for (const char* timing : {"wall_seconds", "setup_seconds", "real_time_factor"}) EXPECT_FALSE(j.contains(timing)) << timing;
}

// The timings go to timing.json: 3 s simulated in 2 s of integration.
TEST(TimingSummary, RealTimeFactorOfTheIntegration) {
  const auto j = timing_summary(3.0, 2.0, 0.25);
  EXPECT_DOUBLE_EQ(j["wall_seconds"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["setup_seconds"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 1.5);
}

TEST(PaperSimulation, TheChainAndTheCaseOfThePaper) {
  const dynamics::ChainSimulationOptions run = paper_simulation(chain::kPaperCases[1], 10.0);
  EXPECT_EQ(run.mode, 3);
  EXPECT_DOUBLE_EQ(run.cable.omega, 20.0);
  EXPECT_DOUBLE_EQ(run.cable.alpha(), 400.0 / 9.81);
  EXPECT_DOUBLE_EQ(run.cable.density, chain::kPaperChain.density);
  EXPECT_DOUBLE_EQ(run.damping, 10.0);
  EXPECT_DOUBLE_EQ(run.duration, 10.0);
}

}  // namespace
}  // namespace helicoseir::report
