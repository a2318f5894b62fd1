// The two discretizations agree (issue 12): the lumped chain and the ANCF cable, built independently,
// give the same 3D verdict at sampled states of modes 1-3 (the paper's cases among them) and the same
// growth rate inside the mode-2 flutter window near alpha = 20 (within 1%) and the same edges of the
// flutter windows of modes 2 and 3 (within 1e-2 in alpha). The bead counts are chosen by measuring the
// lumped chain's own discretization error (Richardson, N against 2N) against these tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "gyroscopic/GyroscopicSpectrum.hpp"
#include "gyroscopic/GyroscopicState.hpp"
#include "gyroscopic/GyroscopicSweep.hpp"
#include "lumped/ModelKind.hpp"
#include "report/StabilityReport.hpp"
#include "LumpedStates.hpp"

namespace helicoseir::lumped {
namespace {

// The default ANCF mesh of the gyroscopic tests, and the bead count whose error is below the tolerances.
constexpr int kElements = 64;
constexpr int kBeads = 200;

template <class Model>
gyroscopic::GyroscopicSpectrum spectrum(const testing::ModelState<Model>& state) {
  gyroscopic::GyroscopicSpectrum s = gyroscopic::gyroscopic_spectrum(state.model, state.q, {});
  EXPECT_TRUE(s.converged()) << s.detail;
  return s;
}

// Same verdict, same stiffness counts, same number of unstable eigenvalues.
TEST(LumpedAgreement, SameVerdictsAsTheAncfCableAtSampledStates) {
  for (auto [alpha, mode] : {std::pair{0.5, 0}, std::pair{5.0, 1}, std::pair{20.0, 1}, std::pair{40.0, 1},
                             std::pair{10.0, 2}, std::pair{14.6789, 2}, std::pair{20.0, 2}, std::pair{30.0, 2},
                             std::pair{25.0, 3}, std::pair{40.7747, 3}, std::pair{60.0, 3}}) {
    const gyroscopic::GyroscopicSpectrum a = spectrum(testing::ancf_state(alpha, mode, kElements));
    const gyroscopic::GyroscopicSpectrum b = spectrum(testing::lumped_state<3>(alpha, mode, kBeads));
    std::printf("mode %d alpha %7.4f: ANCF verdict %d max Re %.6e freq %.6f | lumped verdict %d max Re %.6e freq %.6f\n",
                mode, alpha, static_cast<int>(a.verdict), a.max_real_part, a.frequency, static_cast<int>(b.verdict),
                b.max_real_part, b.frequency);
    EXPECT_EQ(b.verdict, a.verdict) << mode << " " << alpha;
    EXPECT_EQ(b.negative_in_plane, a.negative_in_plane) << mode << " " << alpha;
    EXPECT_EQ(b.negative_out_of_plane, a.negative_out_of_plane) << mode << " " << alpha;
    EXPECT_EQ(b.unstable_count, a.unstable_count) << mode << " " << alpha;
  }
}

// Inside the mode-2 window near alpha = 20: the growth rates agree within 1%, and each model's own
// discretization error (N against 2N; extrapolated, error(N) ~ 4/3 |g_N - g_2N| at second order, the
// ANCF cable converging faster) is well below that.
TEST(LumpedAgreement, GrowthRateInsideTheModeTwoWindowWithinOnePercent) {
  const double alpha = 20.0;
  const gyroscopic::GyroscopicSpectrum ancf = spectrum(testing::ancf_state(alpha, 2, kElements));
  const gyroscopic::GyroscopicSpectrum ancf_fine = spectrum(testing::ancf_state(alpha, 2, 2 * kElements));
  const gyroscopic::GyroscopicSpectrum beads = spectrum(testing::lumped_state<3>(alpha, 2, kBeads));
  const gyroscopic::GyroscopicSpectrum beads_fine = spectrum(testing::lumped_state<3>(alpha, 2, 2 * kBeads));
  ASSERT_EQ(ancf.verdict, gyroscopic::Verdict::Flutter);
  ASSERT_EQ(beads.verdict, gyroscopic::Verdict::Flutter);
  const double lumped_error = 4.0 / 3.0 * std::abs(beads.growth_rate - beads_fine.growth_rate) / beads_fine.growth_rate;
  const double ancf_error = std::abs(ancf.growth_rate - ancf_fine.growth_rate) / ancf_fine.growth_rate;
  const double difference = std::abs(beads.growth_rate - ancf.growth_rate) / ancf.growth_rate;
  std::printf("mode 2, alpha 20: growth ANCF %d: %.8f, %d: %.8f; lumped %d: %.8f, %d: %.8f\n", kElements,
              ancf.growth_rate, 2 * kElements, ancf_fine.growth_rate, kBeads, beads.growth_rate, 2 * kBeads,
              beads_fine.growth_rate);
  std::printf("relative: lumped error %.3e, ANCF error %.3e, difference %.3e; frequency ANCF %.6f lumped %.6f\n",
              lumped_error, ancf_error, difference, ancf.frequency, beads.frequency);
  EXPECT_LT(difference, 1e-2);
  EXPECT_LT(lumped_error, 2e-3);
  EXPECT_LT(ancf_error, 1e-3);
  EXPECT_NEAR(beads.frequency, ancf.frequency, 1e-2 * ancf.frequency);
}

// The narrowest window, mode 4's second (0.044 wide, growth 8.86e-4 sqrt(g/l)), converges slowest in beads:
// at its largest growth (alpha 58.706) 1600 beads are 1.26% off the ANCF cable's 128 elements, 3200 beads
// 0.65% (measured; 1.28% and 0.57% from the command line's statics), while 128 against 256 elements differ
// by 6.3e-4 relative. The beads' error must fall
// (by at least a third per doubling) and reach 1% by 3200.
TEST(LumpedAgreement, GrowthRateInsideTheNarrowestWindowWithinOnePercentOnThreeThousandBeads) {
  const double alpha = 58.706;
  const gyroscopic::GyroscopicSpectrum ancf = spectrum(testing::ancf_state(alpha, 4, 128));
  const gyroscopic::GyroscopicSpectrum ancf_fine = spectrum(testing::ancf_state(alpha, 4, 256));
  const gyroscopic::GyroscopicSpectrum beads = spectrum(testing::lumped_state<3>(alpha, 4, 1600));
  const gyroscopic::GyroscopicSpectrum beads_fine = spectrum(testing::lumped_state<3>(alpha, 4, 3200));
  for (const auto* s : {&ancf, &ancf_fine, &beads, &beads_fine}) ASSERT_EQ(s->verdict, gyroscopic::Verdict::Flutter);
  const double ancf_change = std::abs(ancf_fine.growth_rate - ancf.growth_rate) / ancf.growth_rate;
  const double coarse = std::abs(beads.growth_rate - ancf.growth_rate) / ancf.growth_rate;
  const double fine = std::abs(beads_fine.growth_rate - ancf.growth_rate) / ancf.growth_rate;
  std::printf("mode 4, alpha 58.706: growth ANCF 128 %.6e, 256 %.6e; beads 1600 %.6e (%.2f%%), 3200 %.6e (%.2f%%)\n",
              ancf.growth_rate, ancf_fine.growth_rate, beads.growth_rate, 100 * coarse, beads_fine.growth_rate, 100 * fine);
  EXPECT_LT(ancf_change, 2e-3);
  EXPECT_LT(fine, 1e-2);
  EXPECT_LT(fine, 2.0 / 3.0 * coarse);
}

// alpha where the verdict changes between a and b (flutter at exactly one of them), to `tolerance`.
template <class StateAt>
double verdict_edge(const StateAt& state_at, double a, double b, double tolerance) {
  const auto flutters = [&](double alpha) { return spectrum(state_at(alpha)).verdict == gyroscopic::Verdict::Flutter; };
  const bool flutter_at_a = flutters(a);
  EXPECT_NE(flutter_at_a, flutters(b)) << "no edge in [" << a << ", " << b << "]";
  while (b - a > tolerance) {
    const double middle = 0.5 * (a + b);
    (flutters(middle) == flutter_at_a ? a : b) = middle;
  }
  return 0.5 * (a + b);
}

struct Edge {
  int mode;
  double below, above;  // a bracket from a scan of both models at steps of 0.5
};

// The window edges by bisection on each model's verdict to 1e-3. The lumped chain's edges move at second
// order in 1/N (on 200 beads the start of mode 3's window lies 0.035 early): on 400 beads they agree with
// the ANCF cable's within issue 12's 1e-2 (measured up to 9e-3), and the Richardson extrapolation from 200
// and 400 beads agrees within 3e-3 (measured up to 7e-4, about the bisection's resolution).
void expect_edges_agree(const std::vector<Edge>& edges) {
  for (const Edge& edge : edges) {
    const auto edge_of = [&](auto state_at) { return verdict_edge(state_at, edge.below, edge.above, 1e-3); };
    const double ancf = edge_of([&](double alpha) { return testing::ancf_state(alpha, edge.mode, kElements); });
    const double coarse = edge_of([&](double alpha) { return testing::lumped_state<3>(alpha, edge.mode, kBeads); });
    const double fine = edge_of([&](double alpha) { return testing::lumped_state<3>(alpha, edge.mode, 2 * kBeads); });
    const double extrapolated = fine + (fine - coarse) / 3.0;
    std::printf("mode %d window edge: ANCF %d: %.4f; lumped %d: %.4f, %d: %.4f, extrapolated %.4f\n", edge.mode,
                kElements, ancf, kBeads, coarse, 2 * kBeads, fine, extrapolated);
    EXPECT_NEAR(fine, ancf, 1e-2) << edge.mode;
    EXPECT_NEAR(extrapolated, ancf, 3e-3) << edge.mode;
  }
}

TEST(LumpedAgreement, ModeTwoFlutterWindowEdgesWithinOneHundredth) {
  expect_edges_agree({Edge{2, 19.0, 19.5}, Edge{2, 20.5, 21.0}});
}

TEST(LumpedAgreement, ModeThreeFlutterWindowEdgesWithinOneHundredth) {
  expect_edges_agree({Edge{3, 51.5, 52.0}, Edge{3, 55.5, 56.0}});
}

// The default chain next to mode 5's branch point, where two frequencies of opposite Krein signature nearly
// coincide (LumpedConvergence.TheDefaultBeadsKeepTheOrderOfTheFrequencyPairsAtEveryBranchPoint): the sweep of
// mode 5 to alpha = 57 (a state 0.005 above alpha_5, the uniform samples, the refinement where such pairs
// close) converges without a window, and at each of its states the ANCF cable gives the same verdict. On 400
// beads the pairs are reversed and the sweep opens a window at alpha_5 (measured [55.738, 55.861], two states
// failing beyond it) where the ANCF cable is stable.
TEST(LumpedAgreement, TheDefaultChainHasTheAncfVerdictsNextToModeFivesBranchPoint) {
  gyroscopic::GyroscopicSweepOptions o;
  o.modes = {5};
  o.alpha_max = 57.0;
  o.model = ModelKind::Lumped;
  o.analysis.elements = report::kDefaultBeads;
  const gyroscopic::GyroscopicBranch beads = gyroscopic::gyroscopic_sweep(o).branches.at(0);
  for (const gyroscopic::BranchFailure& f : beads.failures) std::printf("failure at %.6f: %s\n", f.alpha, f.detail.c_str());
  for (const gyroscopic::FlutterWindow& w : beads.windows) std::printf("window [%.6f, %.6f]\n", w.alpha_start, w.alpha_end);
  EXPECT_EQ(beads.status, gyroscopic::BranchStatus::Converged);
  EXPECT_TRUE(beads.windows.empty());
  ASSERT_GE(beads.samples.size(), 5u);
  const ancf::AnalysisOptions ancf_mesh;  // the ANCF cable's default 64 elements
  for (const gyroscopic::GyroscopicSample& sample : beads.samples) {
    const gyroscopic::GyroscopicState ancf = gyroscopic::analyze_state(ancf_mesh, sample.alpha, 5, {});
    ASSERT_TRUE(ancf.converged()) << sample.alpha << ": " << ancf.detail;
    EXPECT_EQ(static_cast<int>(sample.spectrum.verdict), static_cast<int>(ancf.spectrum.verdict)) << sample.alpha;
  }
  std::printf("mode 5 to alpha 57 on %d beads: %zu states, the ANCF verdict at each\n", report::kDefaultBeads,
              beads.samples.size());
}

}  // namespace
}  // namespace helicoseir::lumped
