// The helicoseir's bifurcation diagram checked against what does not come from the continuation: the
// Bessel zeros (branch points), the shooting solver's own solve at fixed alpha (bisection on the node
// count, then Newton; branch points and labelled points), and Kolodner's theorem (no folds, no further branch points, one branch per mode).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "continuation/BifurcationDiagram.hpp"
#include "continuation/HelicoseirProblems.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/NormalForm.hpp"

namespace helicoseir::continuation {
namespace {

const std::vector<double> kLabels = {2, 5, 10, 14.7, 20, 40.8, 50, 100, 200};

const BifurcationDiagram& paper_diagram() {
  static const BifurcationDiagram d = [] {
    DiagramSettings s;
    s.labels = kLabels;
    return compute_diagram(s);
  }();
  return d;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

std::vector<DiagramSpecialPoint> of_type(const BifurcationDiagram& d, SpecialType t, int mode = -1) {
  std::vector<DiagramSpecialPoint> out;
  for (const auto& p : d.special_points) {
    if (p.type == t && (mode < 0 || p.mode == mode)) out.push_back(p);
  }
  return out;
}

TEST(BifurcationDiagram, BranchPointsAreTheBesselValues) {
  // The vertical state is traced to alpha_max = 200 and shows every alpha_n below it: n = 1..9.
  const auto bps = of_type(paper_diagram(), SpecialType::BranchPoint);
  ASSERT_EQ(bps.size(), 9u);
  for (int n = 1; n <= 9; ++n) {
    const double j = linear::bessel_zero_j0(n);
    EXPECT_LT(relative(bps[n - 1].equilibrium.alpha, j * j / 4.0), 1e-10) << "mode " << n;
    EXPECT_EQ(bps[n - 1].mode, n);
  }
}

TEST(BifurcationDiagram, TheCharacteristicFunctionChangesSignAtEachBranchPoint) {
  // An independent solver 10x tighter: dR/dtau0 on the vertical state (J0(2 sqrt(alpha)) up to a
  // positive factor) has opposite signs 1e-11 (relative) below and above each detected branch point.
  shooting::ShootingOptions tight;
  tight.relative_tolerance = 1e-14;
  const shooting::ShootingSolver solver(tight);
  for (const auto& bp : of_type(paper_diagram(), SpecialType::BranchPoint)) {
    const double a = bp.equilibrium.alpha;
    const double below = solver.shoot(0.0, a * (1.0 - 1e-11)).d_tau0;
    const double above = solver.shoot(0.0, a * (1.0 + 1e-11)).d_tau0;
    EXPECT_LT(below * above, 0.0) << "mode " << bp.mode << " alpha " << a;
  }
}

TEST(BifurcationDiagram, NoFoldsAndNoFurtherBranchPointsOnModesOneToFive) {
  const BifurcationDiagram& d = paper_diagram();
  EXPECT_TRUE(of_type(d, SpecialType::Fold).empty());
  // Branch points detected on a mode branch would be listed with a non-zero amplitude.
  for (const auto& bp : of_type(d, SpecialType::BranchPoint)) EXPECT_EQ(bp.equilibrium.tau_free, 0.0);
  ASSERT_EQ(d.branches.size(), 6u);
  EXPECT_DOUBLE_EQ(d.branches[0].points.back().equilibrium.alpha, 200.0);
  for (int n = 1; n <= 5; ++n) {
    const DiagramBranch& b = d.branches[n];
    ASSERT_EQ(b.mode, n);
    // Independent of the detector: alpha strictly increases and the mode (node count) never changes.
    for (std::size_t i = 1; i < b.points.size(); ++i) {
      EXPECT_GT(b.points[i].equilibrium.alpha, b.points[i - 1].equilibrium.alpha) << "mode " << n << " point " << i;
      EXPECT_EQ(b.points[i].equilibrium.mode, n);
      EXPECT_GT(b.points[i].equilibrium.y_free, 0.0);
    }
    EXPECT_NEAR(b.points.back().equilibrium.alpha, 200.0, 1e-11);
  }
}

TEST(BifurcationDiagram, BranchesPassThroughIndependentlySolvedEquilibria) {
  const shooting::ShootingSolver solver;
  for (int n = 1; n <= 5; ++n) {
    const DiagramBranch& b = paper_diagram().branches[n];
    for (std::size_t i = 2; i < b.points.size(); i += 3) {
      const shooting::Equilibrium& e = b.points[i].equilibrium;
      const shooting::Equilibrium ref = solver.solve(e.alpha, n, 2);
      EXPECT_LT(relative(e.y_free, ref.y_free), 1e-10) << "mode " << n << " alpha " << e.alpha;
      EXPECT_LT(relative(e.t_top, ref.t_top), 1e-10) << "mode " << n << " alpha " << e.alpha;
    }
  }
}

TEST(BifurcationDiagram, LabelledPointsOnEveryBranchMatchShootingAtThatAlpha) {
  const shooting::ShootingSolver solver;
  for (int n = 1; n <= 5; ++n) {
    const auto uz = of_type(paper_diagram(), SpecialType::Label, n);
    const auto expected = std::count_if(kLabels.begin(), kLabels.end(),
                                        [&](double a) { return a > linear::critical_alpha(n); });
    ASSERT_EQ(static_cast<long>(uz.size()), expected) << "mode " << n;
    for (const auto& p : uz) {
      const shooting::Equilibrium& e = p.equilibrium;
      EXPECT_TRUE(std::find(kLabels.begin(), kLabels.end(), e.alpha) != kLabels.end()) << e.alpha;
      const shooting::Equilibrium ref = solver.solve(e.alpha, n, 2);
      EXPECT_LT(relative(e.y_free, ref.y_free), 1e-10) << "mode " << n << " alpha " << e.alpha;
      EXPECT_LT(relative(e.t_top, ref.t_top), 1e-10) << "mode " << n << " alpha " << e.alpha;
      EXPECT_LT(relative(e.phi_top_deg, ref.phi_top_deg), 1e-10) << "mode " << n << " alpha " << e.alpha;
      EXPECT_EQ(e.shape.size(), 201u);
    }
  }
}

TEST(BifurcationDiagram, AmplitudeGrowsLikeSquareRootNearTheBranchPoint) {
  // Pitchfork normal form: alpha - alpha_n = c y^2 + O(y^4), so (alpha - alpha_n) / y^2 tends to a
  // constant along the first points of each branch.
  for (int n = 1; n <= 5; ++n) {
    const DiagramBranch& b = paper_diagram().branches[n];
    const double alpha_n = b.points[0].equilibrium.alpha;
    const auto ratio = [&](std::size_t i) {
      const shooting::Equilibrium& e = b.points[i].equilibrium;
      return (e.alpha - alpha_n) / (e.y_free * e.y_free);
    };
    ASSERT_GT(b.points[1].equilibrium.y_free, 0.0);
    EXPECT_LT(b.points[1].equilibrium.y_free, 2e-3);
    EXPECT_LT(relative(ratio(1), ratio(2)), 0.02) << "mode " << n;
  }
}

// The diagram of one mode to 1.01 alpha_n with the given labels.
BifurcationDiagram near_onset_diagram(int mode, const std::vector<double>& labels) {
  DiagramSettings s;
  s.first_mode = s.last_mode = mode;
  s.alpha_max = 1.01 * linear::critical_alpha(mode);
  s.labels = labels;
  return compute_diagram(s);
}

// A labelled alpha near onset is in the diagram with shooting's own solve() value, or the diagram fails
// naming it where solve() refuses it (its amplitude cannot be given to the accuracy bound there).
void expect_label_as_solve_gives_it(int mode, double a) {
  std::optional<shooting::Equilibrium> ref;
  try {
    ref = shooting::ShootingSolver().solve(a, mode, 2);
  } catch (const ConvergenceError&) {
    try {
      near_onset_diagram(mode, {a});
      ADD_FAILURE() << "mode " << mode << ": solve refuses alpha " << a << " but the diagram gave it";
    } catch (const ConvergenceError& e) {
      EXPECT_NE(std::string(e.what()).find(format_number(a)), std::string::npos) << e.what();
    }
    return;
  }
  const auto uz = of_type(near_onset_diagram(mode, {a}), SpecialType::Label);
  ASSERT_EQ(uz.size(), 1u) << "mode " << mode << " alpha " << a;
  EXPECT_EQ(uz[0].equilibrium.alpha, a);
  EXPECT_EQ(uz[0].equilibrium.mode, mode);
  EXPECT_LE(relative(uz[0].equilibrium.y_free, ref->y_free), 1e-12) << "mode " << mode << " alpha " << a;
}

TEST(BifurcationDiagram, LabelsJustAboveTheBranchPointAreSolvesValues) {
  for (int n = 1; n <= 3; ++n) {
    for (const double d : {1e-9, 1e-6, 1e-3}) expect_label_as_solve_gives_it(n, linear::critical_alpha(n) * (1.0 + d));
  }
}

TEST(BifurcationDiagram, LabelsBelowTheFirstContinuationPointAreNotDropped) {
  // The cases: a few ulps above alpha_1 and alpha_2, below the detected branch points.
  expect_label_as_solve_gives_it(1, 1.4457964907367);
  expect_label_as_solve_gives_it(2, 7.6178155859156);
  // Between the branch point and the branch's first traced point (about 5e-7 above alpha_1).
  expect_label_as_solve_gives_it(1, linear::critical_alpha(1) * (1.0 + 1e-7));
}

TEST(BifurcationDiagram, AModeBranchAdmitsOnlyItsOwnNodeCount) {
  // At alpha = 20 modes 1 to 3 exist (alpha_3 = 18.7); their radii from independent solves.
  const shooting::ShootingSolver solver;
  const double p = ModeBranchProblem::parameter(20.0);
  const ModeBranchProblem mode2(solver, 2), any(solver);
  const auto y = [&](int n) { return Eigen::VectorXd::Constant(1, solver.solve(20.0, n, 2).y_free); };
  EXPECT_TRUE(mode2.admissible(y(2), p));
  EXPECT_FALSE(mode2.admissible(y(1), p));
  EXPECT_FALSE(mode2.admissible(y(3), p));
  EXPECT_FALSE(mode2.admissible(-y(2), p));  // the mirror image is the other half of the pitchfork
  EXPECT_TRUE(any.admissible(y(3), p));
}

TEST(BifurcationDiagram, HighModesAreTracedToAlphaTenThousandOnTheirOwnBranch) {
  const shooting::ShootingSolver solver;
  for (const int n : {31, 63}) {  // 63: the last mode born below 1e4
    DiagramSettings s;
    s.first_mode = s.last_mode = n;
    s.alpha_max = 1e4;
    s.labels = {1e4};
    const BifurcationDiagram d = compute_diagram(s);
    const DiagramBranch& b = d.branches.at(1);
    ASSERT_EQ(b.mode, n);
    for (const DiagramBranchPoint& p : b.points) EXPECT_EQ(p.equilibrium.mode, n) << "alpha " << p.equilibrium.alpha;
    EXPECT_NEAR(b.points.back().equilibrium.alpha, 1e4, 1e-8);
    const auto uz = of_type(d, SpecialType::Label);
    ASSERT_EQ(uz.size(), 1u) << "mode " << n;
    const shooting::Equilibrium ref = solver.solve(1e4, n, 2);
    EXPECT_LT(relative(uz[0].equilibrium.y_free, ref.y_free), 1e-10) << "mode " << n;
    // Every tenth branch point against an independent solve at its alpha: to 1e-10 relative, plus the
    // tracer's absolute Newton tolerance 1e-13 max(1, |(y, log alpha)|) <= 1e-12, which dominates for
    // the small radii of high modes near onset (y = 1e-4 to 1e-3).
    for (std::size_t i = 5; i < b.points.size(); i += 10) {
      const shooting::Equilibrium& e = b.points[i].equilibrium;
      const double ref_y = solver.solve(e.alpha, n, 2).y_free;
      EXPECT_LE(std::abs(e.y_free - ref_y), 1e-10 * ref_y + 1e-12) << "mode " << n << " alpha " << e.alpha;
    }
  }
}

TEST(BifurcationDiagram, ModeOneReachesAlphaTenThousandWithoutTheStepCollapsing) {
  DiagramSettings s;
  s.last_mode = 1;
  s.alpha_max = 1e4;
  s.labels = {1e4};
  const BifurcationDiagram d = compute_diagram(s);
  const DiagramBranch& b = d.branches.at(1);
  EXPECT_LT(b.points.size(), 150u);
  for (std::size_t i = 2; i + 1 < b.points.size(); ++i) EXPECT_GT(b.points[i].step, 1e-2) << i;
  const auto uz = of_type(d, SpecialType::Label);
  ASSERT_EQ(uz.size(), 1u);
  const shooting::Equilibrium ref = shooting::ShootingSolver().solve(1e4, 1, 2);
  EXPECT_LT(relative(uz[0].equilibrium.y_free, ref.y_free), 1e-10);
  // Mode 1 tends to the horizontal chain: y_free -> 1.
  EXPECT_GT(uz[0].equilibrium.y_free, 1.0 - 1e-6);
}

TEST(BifurcationDiagram, InvalidSettingsAreInputErrors) {
  const auto fails = [](auto change) {
    DiagramSettings s;
    change(s);
    EXPECT_THROW(validate(s), InputError);
  };
  fails([](DiagramSettings& s) { s.first_mode = 3, s.last_mode = 1; });
  fails([](DiagramSettings& s) { s.first_mode = 0; });
  fails([](DiagramSettings& s) { s.alpha_max = 0.0; });
  fails([](DiagramSettings& s) { s.alpha_max = -5.0; });
  fails([](DiagramSettings& s) { s.alpha_max = 50.0; });  // below alpha_5 = 55.7
  fails([](DiagramSettings& s) { s.alpha_max = std::nan(""); });
  fails([](DiagramSettings& s) { s.labels = {-1.0}; });
  fails([](DiagramSettings& s) { s.labels = {300.0}; });
  fails([](DiagramSettings& s) { s.labels = {std::nan("")}; });
  fails([](DiagramSettings& s) { s.labels = {1.0}; });  // below alpha_1: no mode exists there
  DiagramSettings ok;
  EXPECT_NO_THROW(validate(ok));
}

// Branch switching starts from the normal form: the first point of each mode's branch (free-end radius
// y, the switching seed) lies at alpha_n + (y / c_n)^2 up to the law's next term, 2 |d_n| (alpha - alpha_n)^2,
// and Newton needs fewer iterations there than from alpha_n itself (the start before the normal form).
TEST(BifurcationDiagram, BranchSwitchingStartsFromTheNormalForm) {
  const shooting::ShootingSolver solver;
  int from_law = 0, from_branch_point = 0;
  for (int mode = 1; mode <= 5; ++mode) {
    const DiagramBranch& branch = paper_diagram().branches[mode];
    const double alpha_n = branch.points[0].equilibrium.alpha;
    const DiagramBranchPoint& first = branch.points[1];
    const double y = first.equilibrium.y_free;
    const double distance = first.equilibrium.alpha - alpha_n;
    const double d_n = shooting::pitchfork_coefficients(mode).onset_correction;
    EXPECT_LT(std::abs(first.equilibrium.alpha - onset_alpha(mode, alpha_n, y)),
              4.0 * std::abs(d_n) * distance * distance + 1e-13 * alpha_n) << "mode " << mode;
    from_law += first.newton_iterations;
    // The same first point from alpha_n, as the diagram started before.
    const ModeBranchProblem problem(solver, mode);
    Options o;
    o.max_points = 1;
    int iterations = -1;
    trace(problem, Eigen::VectorXd::Constant(1, y), ModeBranchProblem::parameter(alpha_n), Eigen::Vector2d(1.0, 0.0), o,
          [&](const Point& p) { if (iterations < 0) iterations = p.newton_iterations; });
    from_branch_point += iterations;
  }
  EXPECT_LT(from_law, from_branch_point);
  std::cout << "Newton iterations of the first points, modes 1-5: " << from_law << " from the normal form, "
            << from_branch_point << " from alpha_n\n";
}

}  // namespace
}  // namespace helicoseir::continuation
