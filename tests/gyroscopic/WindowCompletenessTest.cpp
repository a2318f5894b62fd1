// Issue 12 asks the sweep to find every flutter window at least 0.01 wide. A uniform sweep whose step is
// below that width has a state inside each such window whatever its refinement does, so it is the
// reference for the default sweep (step 0.25 and the Krein-gap refinement between its samples). Release
// builds only (tests/gyroscopic/CMakeLists.txt): thousands of states, and nothing a sanitizer would add.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "gyroscopic/GyroscopicSweep.hpp"

namespace helicoseir::gyroscopic {
namespace {

constexpr double kNarrowest = 0.01;

std::vector<FlutterWindow> wide_windows(const GyroscopicBranch& b, double width) {
  std::vector<FlutterWindow> out;
  for (const FlutterWindow& w : b.windows) {
    if (w.alpha_end - w.alpha_start >= width) out.push_back(w);
  }
  return out;
}

GyroscopicSweep timed(const GyroscopicSweepOptions& o, const char* name) {
  const auto start = std::chrono::steady_clock::now();
  GyroscopicSweep s = gyroscopic_sweep(o);
  std::size_t states = 0;
  for (const GyroscopicBranch& b : s.branches) states += b.samples.size();
  std::printf("%s: %zu states, %.1f s\n", name, states,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (const GyroscopicBranch& b : s.branches) {
    for (const FlutterWindow& w : b.windows) std::printf("  mode %d [%.6f, %.6f]\n", b.mode, w.alpha_start, w.alpha_end);
  }
  return s;
}

// Modes 2-5 to alpha = 60 (mode 1 is stable everywhere: GyroscopicSweepTest). The fine sweep's step is
// 0.99 of the narrowest window, so a window of width 0.01 holds a sample; its refinement is off (it asks for
// windows of its own step). Both locate the edges to 1e-4 and report midpoints; their statics start from
// different neighbours, which moves an edge by up to 5e-5 more (RefinementFindsWindowsNarrowerThanTheStep).
TEST(WindowCompleteness, TheDefaultSweepFindsEveryWindowThatAFineUniformSweepFinds) {
  GyroscopicSweepOptions standard;
  standard.modes = {2, 3, 4, 5};
  GyroscopicSweepOptions fine = standard;
  fine.step = 0.99 * kNarrowest;
  fine.narrowest_window = fine.step;
  const GyroscopicSweep reference = timed(fine, "uniform step 0.0099"), sweep = timed(standard, "default");
  ASSERT_EQ(reference.branches.size(), sweep.branches.size());
  for (std::size_t k = 0; k < sweep.branches.size(); ++k) {
    const GyroscopicBranch &r = reference.branches[k], &b = sweep.branches[k];
    EXPECT_EQ(r.status, BranchStatus::Converged) << r.mode;
    EXPECT_EQ(b.status, BranchStatus::Converged) << b.mode;
    // Every window of the reference 0.01 wide or more is found; the default sweep finds none the reference
    // does not have (a narrower one it found must be in the reference too, which holds a sample in it
    // only when it is at least 0.0099 wide: compare down to that width).
    const std::vector<FlutterWindow> expected = wide_windows(r, fine.step), found = wide_windows(b, fine.step);
    ASSERT_EQ(found.size(), expected.size()) << "mode " << b.mode;
    for (std::size_t w = 0; w < expected.size(); ++w) {
      EXPECT_NEAR(found[w].alpha_start, expected[w].alpha_start, 1.5e-4) << "mode " << b.mode << " window " << w;
      EXPECT_NEAR(found[w].alpha_end, expected[w].alpha_end, 1.5e-4) << "mode " << b.mode << " window " << w;
    }
  }
}

}  // namespace
}  // namespace helicoseir::gyroscopic
