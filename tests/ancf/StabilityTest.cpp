// Statics and modal stability against the continuum: the vertical chain's exact spectrum, the shooting
// solution's free-end radius, the n - 1 unstable directions of mode n, the zero crossings at alpha_n, and the
// locking pitfall of the exactly integrated Green strain.
#include <gtest/gtest.h>

#include <cmath>

#include "ancf/EquilibriumStability.hpp"
#include "ancf/ModalStability.hpp"
#include "ancf/StabilitySweep.hpp"
#include "ancf/StaticSolver.hpp"
#include "common/Errors.hpp"
#include "common/Limits.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::ancf {
namespace {

AnalysisOptions options_with(int elements, double ea = 1e6) {
  AnalysisOptions o;
  o.elements = elements;
  o.axial_stiffness = ea;
  return o;
}

TEST(ModalAnalysis, SolvesADiagonalPencilAndCountsNegativePivots) {
  // K = diag(-3, -1, 2, 5, ...), M = 2 I: eigenvalues K_ii / 2, two of them negative.
  const int n = 12;
  Eigen::SparseMatrix<double> k(n, n), m(n, n);
  for (int i = 0; i < n; ++i) {
    k.insert(i, i) = (i == 0 ? -3.0 : i == 1 ? -1.0 : 2.0 + 3.0 * i);
    m.insert(i, i) = 2.0;
  }
  StabilityOptions options;
  options.eigenvalues = 4;
  const ModalResult r = modal_analysis(k, m, -2.0, options);
  ASSERT_EQ(r.eigenvalues.size(), 4u);
  EXPECT_NEAR(r.eigenvalues[0], -1.5, 1e-12);
  EXPECT_NEAR(r.eigenvalues[1], -0.5, 1e-12);
  EXPECT_NEAR(r.eigenvalues[2], 4.0, 1e-12);
  EXPECT_NEAR(r.eigenvalues[3], 5.5, 1e-12);
  EXPECT_EQ(r.unstable_count, 2);
  EXPECT_EQ(r.inertia_unstable, 2);
  EXPECT_EQ(negative_inertia(k), 2);
}

// The straight chain's planar spectrum is lambda_k = j0k^2/4 - alpha exactly. Cubic Hermite elements converge
// like h^6 for the eigenvalues (observed: orders 4.9 and 5.6 on k = 5 from 8 to 16 to 32 elements); the
// extensibility offset of order 1/EA (here 1e-6) stays below the errors compared.
TEST(VerticalState, SpectrumConvergesToTheBesselValues) {
  const double alpha = 2.0;
  const std::vector<double> exact = shooting::ContinuumReference().vertical_eigenvalues(alpha, 5);
  std::vector<double> errors;
  for (int elements : {8, 16, 32}) {
    AnalysisOptions o = options_with(elements);
    o.stability.eigenvalues = 5;
    const EquilibriumStability r = analyze_vertical(alpha, o);
    ASSERT_GE(r.modal.eigenvalues.size(), 5u);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.modal.eigenvalues[k], exact[k], 1e-3 * std::abs(exact[k]));
    errors.push_back(std::abs(r.modal.eigenvalues[4] - exact[4]));
    EXPECT_EQ(r.modal.unstable_count, 1);  // alpha_1 = 1.446 < 2 < alpha_2
    EXPECT_TRUE(r.modal.counts_agree());
  }
  EXPECT_GT(std::log2(errors[0] / errors[1]), 4.5) << errors[0] << " -> " << errors[1];
  EXPECT_GT(std::log2(errors[1] / errors[2]), 4.5) << errors[1] << " -> " << errors[2];
}

TEST(VerticalState, ExtensibilityShiftsTheSpectrumByOrderOneOverEA) {
  const double alpha = 2.0;
  const double exact = shooting::ContinuumReference().vertical_eigenvalues(alpha, 1)[0];
  const double soft = analyze_vertical(alpha, options_with(16, 1e4)).modal.eigenvalues[0] - exact;
  const double stiff = analyze_vertical(alpha, options_with(16, 1e5)).modal.eigenvalues[0] - exact;
  EXPECT_GT(std::abs(soft / stiff), 5.0);
  EXPECT_LT(std::abs(soft / stiff), 20.0);
}

TEST(VerticalState, AnEigenvalueCrossesZeroAtEachCriticalAlpha) {
  for (int n = 1; n <= 4; ++n) {
    const double alpha_n = linear::critical_alpha(n);
    const EquilibriumStability below = analyze_vertical(alpha_n * 0.98, options_with(32));
    const EquilibriumStability above = analyze_vertical(alpha_n * 1.02, options_with(32));
    EXPECT_EQ(below.modal.unstable_count, n - 1) << "n = " << n;
    EXPECT_EQ(above.modal.unstable_count, n) << "n = " << n;
    EXPECT_TRUE(below.modal.counts_agree() && above.modal.counts_agree());
    // The crossing eigenvalue is the n-th lowest: lambda_n = alpha_n - alpha = -+0.02 alpha_n.
    EXPECT_NEAR(below.modal.eigenvalues[n - 1], 0.02 * alpha_n, 1e-3 * alpha_n);
    EXPECT_NEAR(above.modal.eigenvalues[n - 1], -0.02 * alpha_n, 1e-3 * alpha_n);
  }
}

TEST(Statics, FreeEndRadiusConvergesToShootingLikeOneOverEA) {
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(10.0, 1);
  std::vector<double> offsets;
  for (double ea : {1e4, 1e5, 1e6}) {
    const EquilibriumStability r = analyze_equilibrium(e, options_with(32, ea));
    offsets.push_back(r.y_free - e.y_free);
  }
  EXPECT_GT(offsets[0] / offsets[1], 7.0);
  EXPECT_LT(offsets[0] / offsets[1], 13.0);
  EXPECT_LT(std::abs(offsets[2]), 10.0 / 1e6);
}

struct ModeCase {
  double alpha;
  int mode;
};

class ModeCount : public ::testing::TestWithParam<ModeCase> {};

// Mode n has exactly n - 1 unstable directions, with no locking, on the default mesh.
TEST_P(ModeCount, ModeNHasNMinusOneUnstableDirections) {
  const ModeCase c = GetParam();
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(c.alpha, c.mode);
  const EquilibriumStability r = analyze_equilibrium(e, AnalysisOptions{});
  EXPECT_EQ(r.modal.unstable_count, c.mode - 1);
  EXPECT_EQ(r.modal.inertia_unstable, c.mode - 1);
  EXPECT_EQ(r.interior_sign_changes, c.mode - 1);
  EXPECT_FALSE(r.locking_suspected) << r.warnings.front();
  EXPECT_GT(r.min_tension, 0.0);
  EXPECT_NEAR(r.y_free, e.y_free, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Branches, ModeCount,
                         ::testing::Values(ModeCase{1.6, 1}, ModeCase{100.0, 1}, ModeCase{14.7, 2}, ModeCase{100.0, 2},
                                           ModeCase{40.8, 3}, ModeCase{60.0, 4}, ModeCase{100.0, 4},
                                           ModeCase{100.0, 5}));

// The prototype's failure, reproduced with the plain Green strain: spurious compression inside curved
// elements, far beyond the continuum tension. It is flagged; the default element does not lock.
TEST(Locking, PointwiseGreenStrainLocksAndIsFlagged) {
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(20.0, 2);
  AnalysisOptions locking = options_with(32, 1e7);
  locking.discretization.strain_degree = Discretization::kPointwiseStrain;
  const EquilibriumStability bad = analyze_equilibrium(e, locking);
  EXPECT_LT(bad.min_tension, -1.0);
  EXPECT_TRUE(bad.locking_suspected);

  const EquilibriumStability good = analyze_equilibrium(e, options_with(32, 1e7));
  EXPECT_GT(good.min_tension, 0.0);
  EXPECT_LT(good.max_tension_error, 0.02);
  EXPECT_FALSE(good.locking_suspected);
  EXPECT_EQ(good.modal.unstable_count, 1);
}

// Issue 4's count on 64 elements, through the sweep's predicted Newton starts: mode n has n - 1 unstable
// directions at every point to alpha = 200 (the diagram's range, where modes 3-5 zig-zag), confirmed by the
// LDL^T inertia, with no warnings; and the sweep is deterministic.
TEST(Sweep, EveryPointOfModeNHasNMinusOneUnstableDirections) {
  SweepOptions sweep;
  sweep.modes = {1, 2, 3, 4, 5};
  sweep.alpha_max = 200.0;
  sweep.points = 25;
  const std::vector<BranchStability> branches = sweep_stability(sweep);
  ASSERT_EQ(branches.size(), 5u);
  for (const BranchStability& b : branches) {
    ASSERT_EQ(b.points.size(), 25u) << "mode " << b.mode;
    for (const EquilibriumStability& p : b.points) {
      EXPECT_EQ(p.modal.unstable_count, b.mode - 1) << "mode " << b.mode << ", alpha " << p.alpha;
      EXPECT_TRUE(p.modal.counts_agree()) << "mode " << b.mode << ", alpha " << p.alpha;
      EXPECT_TRUE(p.warnings.empty()) << "mode " << b.mode << ", alpha " << p.alpha << ": " << p.warnings.front();
    }
  }
  const std::vector<BranchStability> again = sweep_stability(sweep);
  for (std::size_t i = 0; i < branches.size(); ++i) {
    for (std::size_t k = 0; k < branches[i].points.size(); ++k) {
      EXPECT_EQ(branches[i].points[k].q, again[i].points[k].q);
      EXPECT_EQ(branches[i].points[k].modal.eigenvalues, again[i].points[k].modal.eigenvalues);
    }
  }
}

TEST(Sweep, APointThatDoesNotConvergeIsRecordedAndTheSweepGoesOn) {
  // One Newton iteration and no EA continuation cannot reach any mode-2 equilibrium from its seed.
  SweepOptions sweep;
  sweep.modes = {2, 1};
  sweep.alpha_max = 20.0;
  sweep.points = 3;
  sweep.analysis.statics.direct_iterations = 1;
  sweep.analysis.statics.max_ea_stages = 0;
  const std::vector<BranchStability> branches = sweep_stability(sweep);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_TRUE(branches[0].points.empty());
  ASSERT_EQ(branches[0].failures.size(), 3u);
  for (const SweepFailure& f : branches[0].failures) {
    EXPECT_GT(f.alpha, linear::critical_alpha(2));
    EXPECT_EQ(f.kind, SweepFailure::Kind::NotConverged) << f.reason;
  }
  // The next branch is swept all the same.
  EXPECT_EQ(branches[1].points.size() + branches[1].failures.size(), 3u);
}

TEST(Statics, ArcStartRescuesASharplyTurningHighMode) {
  // Mode 3 at alpha = 180 zig-zags: its slope turns by about 2.5 rad within 0.04 of the length at each
  // turning point, i.e. within ~3 of 64 elements. From unit slopes Newton fails even with the EA
  // continuation; from the arc start it converges to the right equilibrium.
  const AnalysisOptions options = options_with(64);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(180.0, 3);
  const CableModel<2> model = make_model(180.0, options);
  EXPECT_THROW(analyze_equilibrium(model, e, options, model.from_equilibrium(e)), ConvergenceError);
  const EquilibriumStability r = analyze_equilibrium(e, options);
  EXPECT_EQ(r.modal.unstable_count, 2);
  EXPECT_TRUE(r.modal.counts_agree());
  EXPECT_EQ(r.interior_sign_changes, 2);
  EXPECT_NEAR(r.y_free, e.y_free, 2e-4 * e.y_free);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Statics, SteppedEaContinuationReachesWhatDirectNewtonCannot) {
  // Mode 4 at alpha = 150 on 64 elements: Newton from the shooting shape stalls at the target EA; the EA
  // continuation, retrying failed stages with smaller factors, converges to a residual below tolerance.
  const AnalysisOptions options = options_with(64);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(150.0, 4);
  const CableModel<2> model = make_model(150.0, options);
  StaticOptions direct_only = options.statics;
  direct_only.max_ea_stages = 0;
  EXPECT_THROW(solve_static(model, model.from_equilibrium(e), direct_only), ConvergenceError);
  const StaticSolution s = solve_static(model, model.from_equilibrium(e), options.statics);
  EXPECT_GT(s.ea_stages, 1);
  EXPECT_LE(s.residual, options.statics.tolerance);
  const EquilibriumStability r = analyze_equilibrium(model, e, options, s.q);
  EXPECT_EQ(r.modal.unstable_count, 3);
  EXPECT_EQ(r.interior_sign_changes, 3);
  EXPECT_NEAR(r.y_free, e.y_free, 1e-3 * e.y_free);
}

TEST(Analysis, RejectsBadOptions) {
  EXPECT_THROW(analyze_vertical(2.0, options_with(0)), InputError);
  EXPECT_THROW(analyze_vertical(2.0, options_with(8, -5.0)), InputError);
  EXPECT_THROW(analyze_vertical(-1.0, options_with(8)), InputError);
}

// Just above alpha_n Newton at fixed alpha used to fall onto the vertical state and report its count n
// for mode n. Every point from 1e-6 to 1e-3 above alpha_n must be on the discrete mode-n branch (n - 1
// unstable directions, n - 1 sign changes) or be refused; a refusal is allowed only within 1e-5 of
// alpha_n, where the discrete branch point (shifted by the mesh and EA by up to 1e-5 alpha_n) may lie
// above alpha. The amplitudes obey the onset law y^2 = k (alpha - a) of the discrete branch, fitted on the
// two outermost points, to 1%.
TEST(Stability, JustAboveEachBranchPointTheDiscreteBranchIsFound) {
  AnalysisOptions options = options_with(64);
  options.shooting.accuracy = 1e-6;
  for (int n = 1; n <= 3; ++n) {
    const double critical = linear::critical_alpha(n);
    std::vector<std::pair<double, double>> amplitudes;  // (alpha, y_free^2), outermost first
    for (const double distance : {1e-3, 5e-4, 1e-4, 1e-5, 1e-6}) {
      const double alpha = critical * (1 + distance);
      try {
        const EquilibriumStability r = analyze_mode(alpha, n, options);
        EXPECT_EQ(r.modal.unstable_count, n - 1) << "mode " << n << " distance " << distance;
        EXPECT_TRUE(r.modal.counts_agree());
        EXPECT_EQ(r.interior_sign_changes, n - 1);
        amplitudes.emplace_back(alpha, r.y_free * r.y_free);
      } catch (const ConvergenceError& refused) {
        EXPECT_LE(distance, 1e-5) << "mode " << n << ": " << refused.what();
      }
    }
    ASSERT_GE(amplitudes.size(), 3u);
    const auto [a1, y1] = amplitudes[0];
    const auto [a2, y2] = amplitudes[1];
    const double k = (y1 - y2) / (a1 - a2), intercept = a1 - y1 / k;
    EXPECT_NEAR(intercept, critical, 1e-5 * critical) << "mode " << n;
    for (std::size_t i = 2; i < amplitudes.size() && amplitudes[i].first - critical >= 1e-4 * critical; ++i) {
      EXPECT_NEAR(amplitudes[i].second, k * (amplitudes[i].first - intercept), 1e-2 * amplitudes[i].second)
          << "mode " << n << " alpha " << amplitudes[i].first;
    }
  }
}

// 3e-3 above alpha_5 on 64 elements the amplitude-constrained Newton diverged from the rescaled seed (to
// alpha 5.8): the point was refused (exit 3), and so was the continuation along the branch behind it. It
// is reached by continuation in the amplitude, and must be mode 5's: 4 unstable directions (Spectra and
// the LDL^T inertia), 4 sign changes, and the continuum's free-end radius (an independent shooting solve)
// to 1e-3 (the mesh and the shifted branch point give 5e-4 here).
TEST(Stability, AFewThousandthsAboveAlpha5ThePointIsReachedInAmplitude) {
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(55.9039, 5);
  const EquilibriumStability r = analyze_mode(55.9039, 5, options_with(64));
  EXPECT_EQ(r.modal.unstable_count, 4);
  EXPECT_EQ(r.modal.inertia_unstable, 4);
  EXPECT_EQ(r.interior_sign_changes, 4);
  EXPECT_NEAR(r.y_free, e.y_free, 1e-3 * std::abs(e.y_free));
}

TEST(Stability, DiscreteBranchPointConvergesToTheBesselValue) {
  // alpha_n^h - alpha_n = m(h) - c / EA: the stretched chain is longer by O(1 / EA), which lowers alpha_n,
  // and a coarse mesh raises it (Ritz values converge from above). The differences between EAs cancel the
  // mesh part and must scale like 1 / EA.
  for (int n = 1; n <= 3; ++n) {
    const double critical = linear::critical_alpha(n);
    const auto shift = [&](int elements, double ea) {
      const AnalysisOptions options = options_with(elements, ea);
      return discrete_branch_point(make_model(critical, options), n, options) - critical;
    };
    const double s3 = shift(32, 1e3), s4 = shift(32, 1e4), s5 = shift(32, 1e5);
    EXPECT_LT(s3, s4) << "mode " << n;
    EXPECT_NEAR((s3 - s4) / (s4 - s5), 10.0, 0.1) << "mode " << n;
    EXPECT_LT(std::abs(shift(64, 1e6)), 1e-5 * critical) << "mode " << n;
  }
}

TEST(Stability, BelowTheDiscreteBranchPointTheModeIsRefusedNotCounted) {
  // On 6 elements mode 3's discrete branch point lies above alpha_3: between the two the continuum mode
  // exists but the discrete one does not, and the vertical state's count must not be reported for it.
  const AnalysisOptions options = options_with(6);
  const double critical = linear::critical_alpha(3);
  const double discrete = discrete_branch_point(make_model(critical, options), 3, options);
  ASSERT_GT(discrete, critical * (1 + 1e-4));
  EXPECT_THROW(analyze_mode(0.5 * (critical + discrete), 3, options), ConvergenceError);
}

// Bending stiffness raises the branch points: at alpha = 14.7 the vertical state loses its second
// unstable direction between EI = 0.02 and 0.03, so mode 2 exists at EI = 0.02 (reached by continuation in
// EI from the flexible chain) and not at EI = 16, which is refused as absent rather than as a failure.
TEST(Stability, BendingStiffnessIsReachedByContinuationOrTheModeIsAbsent) {
  AnalysisOptions options = options_with(64);
  options.bending_stiffness = 0.02;
  EXPECT_EQ(analyze_vertical(14.7, options).modal.unstable_count, 2);
  const EquilibriumStability stiff = analyze_mode(14.7, 2, options);
  EXPECT_EQ(stiff.interior_sign_changes, 1);
  EXPECT_TRUE(stiff.modal.counts_agree());
  options.bending_stiffness = 0.03;
  EXPECT_EQ(analyze_vertical(14.7, options).modal.unstable_count, 1);
  options.bending_stiffness = 16.0;
  EXPECT_THROW(analyze_mode(14.7, 2, options), DiscreteModeAbsent);
  // A sweep records such a point by its kind, not only by its message.
  SweepOptions sweep;
  sweep.modes = {2};
  sweep.alpha_max = 14.7;
  sweep.points = 1;
  sweep.analysis = options;
  const BranchStability branch = sweep_stability(sweep).front();
  ASSERT_EQ(branch.failures.size(), 1u);
  EXPECT_EQ(branch.failures.front().kind, SweepFailure::Kind::ModeAbsent);
}

// Issue 15, item 14: high modes at high alpha zig-zag, and each corner turns by nearly pi within about
// 2 / kappa, kappa up to alpha / 2 at the last one. On the default 256 elements Newton stalled for each of
// these points (exit 3), also when continued along the branch; on the mesh elements_to_follow gives (at
// most kMaxTurnPerElement per element, within kMaxElements) it reaches the equilibrium. Each is checked
// against the continuum, independently of the mesh: mode n has n - 1 unstable directions (Spectra and the
// LDL^T inertia), n - 1 sign changes, no locking, and the shooting free-end radius to 1e-4 (measured 1e-6
// to 4.1e-5, mode 5 at 1e4; the stretch of EA = 1e6 under tensions up to 28 mu g l is of that order).
struct SharpPoint {
  double alpha;
  int mode;
};
void PrintTo(const SharpPoint& p, std::ostream* os) { *os << "mode " << p.mode << " at alpha " << p.alpha; }
class SharpCorners : public testing::TestWithParam<SharpPoint> {};

TEST_P(SharpCorners, TheMeshThatFollowsTheShapeReachesTheContinuumEquilibrium) {
  const auto [alpha, mode] = GetParam();
  AnalysisOptions options = options_with(256);
  const shooting::Equilibrium e = shooting::ShootingSolver(options.shooting).solve(alpha, mode);
  options.elements = elements_to_follow(e, options.shooting);
  ASSERT_GT(options.elements, 256);
  ASSERT_LE(options.elements, kMaxElements);
  const EquilibriumStability r = analyze_mode(alpha, mode, options);
  EXPECT_EQ(r.modal.unstable_count, mode - 1);
  EXPECT_EQ(r.modal.inertia_unstable, mode - 1);
  EXPECT_EQ(r.interior_sign_changes, mode - 1);
  EXPECT_FALSE(r.locking_suspected) << r.max_tension_error;
  EXPECT_NEAR(r.y_free, e.y_free, 1e-4 * e.y_free);
}

INSTANTIATE_TEST_SUITE_P(HighAlpha, SharpCorners,
                         testing::Values(SharpPoint{1e4, 10}, SharpPoint{1e4, 5}, SharpPoint{1e4, 8},
                                         SharpPoint{1e4, 15}, SharpPoint{1e3, 10}, SharpPoint{3e3, 10}),
                         [](const testing::TestParamInfo<SharpPoint>& info) {
                           return "mode" + std::to_string(info.param.mode) + "_alpha" +
                                  std::to_string(static_cast<int>(info.param.alpha));
                         });

// On a mesh too coarse for the shape the failure says so by its type and names the mesh to use (the one
// that converges above).
TEST(SharpCorners, ACoarseMeshIsRefusedNamingTheMeshThatFollowsTheShape) {
  const AnalysisOptions options = options_with(256);
  const shooting::Equilibrium e = shooting::ShootingSolver(options.shooting).solve(1e4, 10);
  try {
    analyze_equilibrium(e, options);
    ADD_FAILURE() << "converged on 256 elements";
  } catch (const MeshTooCoarse& coarse) {
    EXPECT_EQ(coarse.elements_needed(), elements_to_follow(e, options.shooting));
    EXPECT_NE(std::string(coarse.what()).find("use --elements " + std::to_string(coarse.elements_needed()) + " or more"),
              std::string::npos)
        << coarse.what();
  }
  // The curvature behind the count, by the force balance normal to the chain at its last corner,
  // kappa = (alpha |y| cos(phi) - sin(phi)) / T with |y| = 0.052, phi near 0, T near 0.1: about 5000 per l,
  // so some 50000 elements at 0.1 rad each.
  EXPECT_NEAR(elements_to_follow(e, options.shooting), 50000, 2500);
}

// With refine_mesh_for_shape, analyze_mode solves such a point again on the mesh that follows the shape and
// says so: mode 8 at alpha 500 fails on 256 elements (0.9 rad per element length) and gives the same answer
// as a direct solve on elements_to_follow's mesh, bit for bit, which agrees with the continuum (7 unstable
// directions, y_free within 1e-5 of the shooting's; measured 5.4e-8). A point that converges on its mesh is
// kept there although its tangent turns by more than kMaxTurnPerElement (mode 8 at alpha 400: 0.7 rad per
// element), so the rule is not a test run before the first attempt.
TEST(SharpCorners, AnalyzeModeRefinesAMeshTooCoarseForTheShapeWhenAllowed) {
  AnalysisOptions options = options_with(256);
  options.refine_mesh_for_shape = true;
  const shooting::Equilibrium e = shooting::ShootingSolver(options.shooting).solve(500.0, 8);
  const EquilibriumStability r = analyze_mode(500.0, 8, options);
  EXPECT_EQ(r.refined_from, 256);
  EXPECT_EQ(r.elements, elements_to_follow(e, options.shooting));
  EXPECT_EQ(r.modal.unstable_count, 7);
  EXPECT_EQ(r.modal.inertia_unstable, 7);
  EXPECT_NEAR(r.y_free, e.y_free, 1e-5);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("solved on " + std::to_string(r.elements)), std::string::npos) << r.warnings.back();

  AnalysisOptions given = options_with(r.elements);
  const EquilibriumStability direct = analyze_mode(500.0, 8, given);
  EXPECT_EQ(direct.refined_from, 0);
  EXPECT_EQ(direct.y_free, r.y_free);
  EXPECT_EQ(direct.modal.eigenvalues, r.modal.eigenvalues);

  const shooting::Equilibrium sharp = shooting::ShootingSolver(options.shooting).solve(400.0, 8);
  ASSERT_GT(elements_to_follow(sharp, options.shooting), 256);
  const EquilibriumStability kept = analyze_mode(400.0, 8, options);
  EXPECT_EQ(kept.refined_from, 0);
  EXPECT_EQ(kept.elements, 256);
  EXPECT_EQ(kept.modal.unstable_count, 7);
}

}  // namespace
}  // namespace helicoseir::ancf
