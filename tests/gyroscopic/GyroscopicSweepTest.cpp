// The sweep along the branches and its flutter windows, each edge and maximum checked by direct states.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/Errors.hpp"
#include "gyroscopic/GyroscopicSweep.hpp"
#include "linear/BesselLinearization.hpp"
#include "lumped/ModelKind.hpp"
#include "report/StabilityReport.hpp"

namespace helicoseir::gyroscopic {
namespace {

GyroscopicSweepOptions sweep_of(std::vector<int> modes, double alpha_max) {
  GyroscopicSweepOptions o;
  o.modes = std::move(modes);
  o.alpha_max = alpha_max;
  return o;
}

GyroscopicSweep run(const GyroscopicSweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  GyroscopicSweep s = gyroscopic_sweep(o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const GyroscopicBranch& b : s.branches) {
    std::printf("mode %d: %zu samples (%d refined, %d for edges and maxima), %zu failures, %.2f s total\n", b.mode,
                b.samples.size(), b.refined_states, b.edge_states, b.failures.size(), seconds);
    for (const BranchFailure& f : b.failures) std::printf("  failure at %.6f: %s\n", f.alpha, f.detail.c_str());
    for (const FlutterWindow& w : b.windows) {
      std::printf("  window [%.6f, %.6f] max growth %.6e at %.6f, frequency %.6f%s%s\n", w.alpha_start, w.alpha_end,
                  w.max_growth, w.alpha_at_max, w.frequency, w.open_start ? " (open start)" : "",
                  w.open_end ? " (open end)" : "");
    }
  }
  return s;
}

Verdict verdict_at(double alpha, int mode, const ancf::AnalysisOptions& analysis) {
  const GyroscopicState s = analyze_state(analysis, alpha, mode, {});
  EXPECT_TRUE(s.converged()) << s.detail;
  return s.spectrum.verdict;
}

// Mode 2 has one flutter window below alpha = 60 on the default mesh, mode 3 two (the lumped cross-check
// has mode 2 [19.388, 20.865] and mode 3 [51.917, 55.953] on 400 beads; the narrower one of mode 3 near
// alpha 30 is found here). Each edge is checked by direct states (analyze_state, with its own statics)
// 3e-5 outside and inside it: the sweep brackets it to 2e-5, so the midpoint it reports is within 1e-5 and
// the checks have a margin of 2e-5 for the direct states' own statics.
TEST(GyroscopicSweep, FlutterWindowEdgesAreVerifiedByDirectStates) {
  const GyroscopicSweepOptions o = sweep_of({2, 3}, 60.0);
  const GyroscopicSweep s = run(o);
  ASSERT_EQ(s.branches.size(), 2u);
  ASSERT_EQ(s.branches[0].windows.size(), 1u);
  ASSERT_EQ(s.branches[1].windows.size(), 2u);
  for (const GyroscopicBranch& b : s.branches) {
    EXPECT_EQ(b.status, BranchStatus::Converged) << b.mode;
    for (const FlutterWindow& w : b.windows) {
      EXPECT_FALSE(w.open_start || w.open_end);
      EXPECT_EQ(verdict_at(w.alpha_start - 3e-5, b.mode, o.analysis), Verdict::Stable) << b.mode;
      EXPECT_EQ(verdict_at(w.alpha_start + 3e-5, b.mode, o.analysis), Verdict::Flutter) << b.mode;
      EXPECT_EQ(verdict_at(w.alpha_end - 3e-5, b.mode, o.analysis), Verdict::Flutter) << b.mode;
      EXPECT_EQ(verdict_at(w.alpha_end + 3e-5, b.mode, o.analysis), Verdict::Stable) << b.mode;
      // The growth at the maximum is that of a direct state there to 3e-6 |lambda| (the direct state's own
      // statics; the growth is 0.6% of |lambda| in the narrow window of mode 3), and larger than 0.01 to
      // either side.
      const GyroscopicState peak = analyze_state(o.analysis, w.alpha_at_max, b.mode, {});
      EXPECT_NEAR(peak.spectrum.growth_rate, w.max_growth, 3e-6 * w.frequency);
      EXPECT_NEAR(peak.spectrum.frequency, w.frequency, 3e-6 * w.frequency);
      for (double side : {-0.01, 0.01}) {
        EXPECT_LT(analyze_state(o.analysis, w.alpha_at_max + side, b.mode, {}).spectrum.growth_rate, w.max_growth);
      }
    }
  }
  EXPECT_NEAR(s.branches[0].windows[0].alpha_start, 19.388, 1e-2);
  EXPECT_NEAR(s.branches[0].windows[0].alpha_end, 20.865, 1e-2);
  EXPECT_NEAR(s.branches[1].windows[1].alpha_start, 51.917, 1e-2);
  EXPECT_NEAR(s.branches[1].windows[1].alpha_end, 55.953, 1e-2);
}

// The one window of `mode` below alpha_max, found at `coarse_step` (no sample in it) by refining where the
// Krein-opposite frequencies cross, with the edges of the default step's sweep to 4e-5; that window.
FlutterWindow expect_refinement_finds_the_window(int mode, double alpha_max, double coarse_step) {
  GyroscopicSweepOptions fine = sweep_of({mode}, alpha_max);
  GyroscopicSweepOptions coarse = fine;
  coarse.step = coarse_step;
  const GyroscopicSweep f = run(fine), c = run(coarse);
  EXPECT_EQ(f.branches[0].windows.size(), 1u);
  EXPECT_EQ(c.branches[0].windows.size(), 1u);
  if (f.branches[0].windows.size() != 1 || c.branches[0].windows.size() != 1) return {};
  EXPECT_GT(c.branches[0].refined_states, 0);
  // Each sweep reports the midpoint of a bracket of 2e-5, within 1e-5 of where its verdicts change, and
  // where they change moves by up to the 2e-5 that FlutterWindowEdgesAreVerifiedByDirectStates allows a
  // direct state (each state's statics start from other neighbours).
  constexpr double kAgreement = 4e-5;
  EXPECT_NEAR(c.branches[0].windows[0].alpha_start, f.branches[0].windows[0].alpha_start, kAgreement);
  EXPECT_NEAR(c.branches[0].windows[0].alpha_end, f.branches[0].windows[0].alpha_end, kAgreement);
  return f.branches[0].windows[0];
}

// Sampled ten times more coarsely than the default (8 steps of 2.66 from alpha_3 to 40, none of them in
// the window): mode 3's window near 30 (0.61 wide).
TEST(GyroscopicSweep, RefinementFindsWindowsNarrowerThanTheStep) { expect_refinement_finds_the_window(3, 40.0, 3.0); }

// Mode 4's first window, [48.7173, 48.7857] on 64 elements (0.068 wide), between two samples of a step of 2.
TEST(GyroscopicSweep, RefinementFindsModeFoursNarrowWindowAsTheFineSweep) {
  const FlutterWindow w = expect_refinement_finds_the_window(4, 50.0, 2.0);
  EXPECT_NEAR(w.alpha_start, 48.7173, 1e-4);
  EXPECT_NEAR(w.alpha_end, 48.7857, 1e-4);
}

// The uniform samples start a step above alpha_n: the sweep also samples half the narrowest window above
// it, so that no window that wide can open at the branch point unseen.
TEST(GyroscopicSweep, SamplesNextToTheBranchPoint) {
  GyroscopicSweepOptions o = sweep_of({1, 2, 3}, 22.0);
  o.step = 1.0;
  for (const GyroscopicBranch& b : run(o).branches) {
    ASSERT_FALSE(b.samples.empty()) << b.mode;
    EXPECT_EQ(b.status, BranchStatus::Converged) << b.mode;
    EXPECT_NEAR(b.samples.front().alpha, b.alpha_start + 0.5 * o.narrowest_window, 1e-12 * b.alpha_start) << b.mode;
  }
}

// The branch starts at the model's own branch point where that lies above alpha_n (the ANCF cable's, by
// 3.2e-5 for mode 4 on 64 elements), and at alpha_n where it lies below (the lumped chain's: 0.0169 on 400
// beads), the sample next to it half the narrowest window above.
TEST(GyroscopicSweep, TheBranchStartsAtTheModelsOwnBranchPoint) {
  GyroscopicSweepOptions o = sweep_of({4}, 35.5);
  const GyroscopicBranch ancf = run(o).branches.front();
  const double critical = linear::critical_alpha(4);
  EXPECT_NEAR(ancf.alpha_start - critical, 3.2e-5, 2e-6);
  o.model = lumped::ModelKind::Lumped;
  o.analysis.elements = 400;
  const GyroscopicBranch beads = run(o).branches.front();
  EXPECT_EQ(beads.alpha_start, critical);
  for (const GyroscopicBranch& b : {ancf, beads}) {
    EXPECT_EQ(b.status, BranchStatus::Converged);
    EXPECT_NEAR(b.samples.front().alpha, b.alpha_start + 0.5 * o.narrowest_window, 1e-12 * critical);
  }
}

// The default lumped chain's sweep of modes 4 and 5 to alpha = 60 converges at every state and finds the
// ANCF cable's windows at least 0.01 wide (64 elements), edges within issue 12's 1e-2 (measured up to
// 3.8e-4 on 1600 beads), the growth in mode 4's first window within 1% (measured 0.046%; not in its second,
// which converges slowest in beads: 0.75% here, 1.3% against 128 elements, tests/lumped). On 400 beads the chain's mode 5 starts in a
// window [55.738, 55.822] that 800 and 1600 beads and the ANCF cable do not have (tests/lumped).
TEST(GyroscopicSweep, TheLumpedChainFindsTheAncfWindowsOfModesFourAndFive) {
  const auto wide = [](const GyroscopicSweep& s) {
    std::vector<FlutterWindow> out;
    for (const FlutterWindow& w : s.windows()) {
      if (w.alpha_end - w.alpha_start >= 0.01) out.push_back(w);
    }
    return out;
  };
  GyroscopicSweepOptions o = sweep_of({4, 5}, 60.0);
  const std::vector<FlutterWindow> ancf = wide(run(o));
  o.model = lumped::ModelKind::Lumped;
  o.analysis.elements = report::kDefaultBeads;
  const GyroscopicSweep beads = run(o);
  for (const GyroscopicBranch& b : beads.branches) EXPECT_EQ(b.status, BranchStatus::Converged) << b.mode;
  const std::vector<FlutterWindow> lumped = wide(beads);
  ASSERT_EQ(lumped.size(), ancf.size());
  ASSERT_EQ(ancf.size(), 2u);
  for (std::size_t k = 0; k < ancf.size(); ++k) {
    EXPECT_EQ(lumped[k].mode, ancf[k].mode);
    EXPECT_NEAR(lumped[k].alpha_start, ancf[k].alpha_start, 1e-2) << k;
    EXPECT_NEAR(lumped[k].alpha_end, ancf[k].alpha_end, 1e-2) << k;
  }
  EXPECT_NEAR(lumped[0].max_growth, ancf[0].max_growth, 1e-2 * ancf[0].max_growth);
  for (const GyroscopicBranch& b : beads.branches) {
    for (const GyroscopicSample& p : b.samples) {
      EXPECT_EQ(std::count(p.warnings.begin(), p.warnings.end(), StateWarning::FrequencyPairReversed), 0) << b.mode;
    }
  }
}

// 400 beads reverse mode 5's frequency pairs at its branch point (GyroscopicState.hpp): every sample of the
// branch carries the flag, the false window next to alpha_5 among them.
TEST(GyroscopicSweep, EverySampleOfAModeWithAReversedPairIsFlagged) {
  GyroscopicSweepOptions o = sweep_of({5}, 55.9);
  o.model = lumped::ModelKind::Lumped;
  o.analysis.elements = 400;
  const GyroscopicSweep s = run(o);
  ASSERT_EQ(s.branches.size(), 1u);
  ASSERT_FALSE(s.branches[0].samples.empty());
  EXPECT_FALSE(s.branches[0].windows.empty());
  for (const GyroscopicSample& p : s.branches[0].samples) {
    EXPECT_EQ(std::count(p.warnings.begin(), p.warnings.end(), StateWarning::FrequencyPairReversed), 1) << p.alpha;
  }
}

bool same_samples(const GyroscopicBranch& x, const GyroscopicBranch& y) {
  if (x.samples.size() != y.samples.size() || x.windows.size() != y.windows.size()) return false;
  for (std::size_t k = 0; k < x.samples.size(); ++k) {
    const GyroscopicSpectrum &a = x.samples[k].spectrum, &b = y.samples[k].spectrum;
    if (x.samples[k].alpha != y.samples[k].alpha || a.eigenvalues != b.eigenvalues || a.krein != b.krein ||
        a.max_real_part != b.max_real_part) {
      return false;
    }
  }
  for (std::size_t k = 0; k < x.windows.size(); ++k) {
    const FlutterWindow &a = x.windows[k], &b = y.windows[k];
    if (a.alpha_start != b.alpha_start || a.alpha_end != b.alpha_end || a.max_growth != b.max_growth ||
        a.alpha_at_max != b.alpha_at_max || a.frequency != b.frequency) {
      return false;
    }
  }
  return true;
}

// One thread or two: the same samples and windows, bit for bit.
TEST(GyroscopicSweep, ResultsAreIdenticalForAnyThreadCount) {
  GyroscopicSweepOptions one = sweep_of({0, 1, 2}, 22.0);
  one.step = 0.5;
  one.threads = 1;
  GyroscopicSweepOptions two = one;
  two.threads = 2;
  const GyroscopicSweep a = run(one), b = run(two);
  ASSERT_EQ(a.branches.size(), b.branches.size());
  for (std::size_t k = 0; k < a.branches.size(); ++k) EXPECT_TRUE(same_samples(a.branches[k], b.branches[k])) << k;
  // The vertical state and mode 1 are stable throughout; mode 2 has its window.
  EXPECT_TRUE(a.branches[0].windows.empty());
  EXPECT_TRUE(a.branches[1].windows.empty());
  EXPECT_EQ(a.branches[2].windows.size(), 1u);
  for (const GyroscopicSample& s : a.branches[1].samples) EXPECT_EQ(s.spectrum.verdict, Verdict::Stable) << s.alpha;
}

// With damping relative to the rotating frame, Kelvin-Tait-Chetaev on every sampled state: the count of
// eigenvalues with positive real part is the negative stiffness count (2 (n - 1) for mode n).
TEST(GyroscopicSweep, DampedUnstableCountIsTheNegativeStiffnessCountEverywhere) {
  GyroscopicSweepOptions o = sweep_of({1, 2, 3}, 45.0);
  o.step = 1.0;
  o.spectrum.damping = 0.5;
  const GyroscopicSweep s = run(o);
  for (const GyroscopicBranch& b : s.branches) {
    EXPECT_FALSE(b.samples.empty());
    for (const GyroscopicSample& sample : b.samples) {
      EXPECT_EQ(sample.spectrum.unstable_count, sample.spectrum.negative_stiffness()) << b.mode << " " << sample.alpha;
      EXPECT_EQ(sample.spectrum.negative_stiffness(), 2 * (b.mode - 1)) << b.mode << " " << sample.alpha;
    }
  }
}

TEST(GyroscopicSweep, RefusesOptionsOutOfRange) {
  const auto refused = [](auto change) {
    GyroscopicSweepOptions o;
    change(o);
    EXPECT_THROW(gyroscopic_sweep(o), InputError);
  };
  refused([](GyroscopicSweepOptions& o) { o.modes.clear(); });
  refused([](GyroscopicSweepOptions& o) { o.modes = {-1}; });
  refused([](GyroscopicSweepOptions& o) { o.alpha_max = 0.0; });
  refused([](GyroscopicSweepOptions& o) { o.step = 0.0; });
  refused([](GyroscopicSweepOptions& o) { o.edge_tolerance = 0.1; });
  refused([](GyroscopicSweepOptions& o) { o.threads = -2; });
}

}  // namespace
}  // namespace helicoseir::gyroscopic
