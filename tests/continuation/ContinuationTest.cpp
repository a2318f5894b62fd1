// The generic pseudo-arclength layer on textbook problems whose folds, branch points and labelled points
// are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/Errors.hpp"
#include "continuation/Continuation.hpp"

namespace helicoseir::continuation {
namespace {

// u^2 + lambda^2 = 1: folds at lambda = +-1 (u = 0).
struct Circle : Problem {
  int dimension() const override { return 1; }
  Evaluation evaluate(const Eigen::VectorXd& u, double l) const override {
    return scalar_evaluation(u(0) * u(0) + l * l - 1.0, 2.0 * u(0), 2.0 * l);
  }
};

// lambda e^u = u (scalar Bratu/Gelfand): lambda = u e^-u has its fold at u = 1, lambda = 1/e.
struct Gelfand : Problem {
  int dimension() const override { return 1; }
  Evaluation evaluate(const Eigen::VectorXd& u, double l) const override {
    const double e = std::exp(u(0));
    return scalar_evaluation(l * e - u(0), l * e - 1.0, e);
  }
};

// Two decoupled pitchforks u_k (lambda - k - u_k^2) = 0: branch points of the trivial state at 1 and 2.
struct TwoPitchforks : Problem {
  int dimension() const override { return 2; }
  Evaluation evaluate(const Eigen::VectorXd& u, double l) const override {
    Evaluation e;
    e.residual = Eigen::Vector2d(u(0) * (l - 1.0 - u(0) * u(0)), u(1) * (l - 2.0 - u(1) * u(1)));
    e.jacobian_u = Eigen::Matrix2d::Zero();
    e.jacobian_u(0, 0) = l - 1.0 - 3.0 * u(0) * u(0);
    e.jacobian_u(1, 1) = l - 2.0 - 3.0 * u(1) * u(1);
    e.jacobian_lambda = Eigen::Vector2d(u(0), u(1));
    return e;
  }
};

// u = lambda, undefined beyond lambda = 1/2.
struct BrokenLine : Problem {
  int dimension() const override { return 1; }
  Evaluation evaluate(const Eigen::VectorXd& u, double l) const override {
    const double f = l > 0.5 ? std::numeric_limits<double>::quiet_NaN() : u(0) - l;
    return scalar_evaluation(f, 1.0, -1.0);
  }
};

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(v.size());
  int i = 0;
  for (double d : v) x(i++) = d;
  return x;
}

std::vector<SpecialPoint> of_type(const Branch& b, SpecialType t) {
  std::vector<SpecialPoint> out;
  for (const auto& s : b.special_points) {
    if (s.type == t) out.push_back(s);
  }
  return out;
}

TEST(Continuation, CircleFoldsAreLocatedAtLambdaPlusMinusOne) {
  Options o;
  o.ds = 0.1;
  o.ds_max = 0.3;
  o.max_special_points = 2;
  const Branch b = trace(Circle{}, vec({1.0}), 0.0, vec({0.0, 1.0}), o);
  ASSERT_EQ(b.stop, StopReason::SpecialPoints);
  const auto folds = of_type(b, SpecialType::Fold);
  ASSERT_EQ(folds.size(), 2u);
  EXPECT_NEAR(folds[0].point.lambda, 1.0, 1e-12);
  EXPECT_NEAR(folds[0].point.u(0), 0.0, 1e-7);
  EXPECT_NEAR(folds[1].point.lambda, -1.0, 1e-12);
  EXPECT_NEAR(folds[1].point.u(0), 0.0, 1e-7);
  // The branch ends at the second fold, having gone half round: u < 0 there before.
  EXPECT_NEAR(b.points.back().lambda, -1.0, 1e-12);
  for (const Point& p : b.points) {
    EXPECT_LT(std::abs(p.u(0) * p.u(0) + p.lambda * p.lambda - 1.0), 1e-11);
    EXPECT_NEAR(p.tangent.norm(), 1.0, 1e-14);
  }
  EXPECT_TRUE(of_type(b, SpecialType::BranchPoint).empty());
}

TEST(Continuation, StepsStayWithinBoundsAndGrowOnFastConvergence) {
  Options o;
  o.ds = 0.01;
  o.ds_max = 0.2;
  o.max_points = 40;
  const Branch b = trace(Circle{}, vec({1.0}), 0.0, vec({0.0, 1.0}), o);
  ASSERT_EQ(b.points.size(), 40u);
  EXPECT_EQ(b.stop, StopReason::MaxPoints);
  EXPECT_EQ(b.points[0].step, 0.0);
  EXPECT_DOUBLE_EQ(b.points[1].step, 0.01);
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    EXPECT_GE(b.points[i].step, o.ds_min);
    EXPECT_LE(b.points[i].step, o.ds_max);
    // The achieved step is the distance along the tangent from the previous point: for a chord of the
    // unit circle, 2 sin(angle / 2) <= step * sqrt(1 + O(step^2)).
    const double chord = (Eigen::Vector2d(b.points[i].u(0), b.points[i].lambda) -
                          Eigen::Vector2d(b.points[i - 1].u(0), b.points[i - 1].lambda)).norm();
    EXPECT_NEAR(chord, b.points[i].step, 0.6 * std::pow(b.points[i].step, 2));
  }
  EXPECT_DOUBLE_EQ(b.points.back().step, o.ds_max);
}

TEST(Continuation, GelfandFoldAtOneOverE) {
  Options o;
  o.max_special_points = 1;
  const Branch b = trace(Gelfand{}, vec({0.0}), 0.0, vec({1.0, 1.0}), o);
  const auto folds = of_type(b, SpecialType::Fold);
  ASSERT_EQ(folds.size(), 1u);
  EXPECT_NEAR(folds[0].point.lambda, std::exp(-1.0), 1e-13);
  EXPECT_NEAR(folds[0].point.u(0), 1.0, 1e-8);
}

TEST(Continuation, LabelsAreLocatedOnEveryCrossing) {
  Options o;
  o.max_special_points = 2;
  o.labels = {0.5, -0.25};
  const Branch b = trace(Circle{}, vec({1.0}), 0.0, vec({0.0, 1.0}), o);
  const auto uz = of_type(b, SpecialType::Label);
  // lambda = 0.5 on the way up (u > 0) and down (u < 0), then -0.25 with u < 0.
  ASSERT_EQ(uz.size(), 3u);
  EXPECT_NEAR(uz[0].point.lambda, 0.5, 1e-13);
  EXPECT_NEAR(uz[0].point.u(0), std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(uz[1].point.u(0), -std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(uz[2].point.lambda, -0.25, 1e-13);
  EXPECT_NEAR(uz[2].point.u(0), -std::sqrt(1.0 - 0.0625), 1e-12);
  EXPECT_DOUBLE_EQ(uz[2].label, -0.25);
  // Each is corrected on the hyperplane lambda = label itself.
  for (const auto& p : uz) EXPECT_EQ(p.point.lambda, p.label);
}

// The circle, counting its evaluations.
struct CountingCircle : Circle {
  mutable int evaluations = 0;
  Evaluation evaluate(const Eigen::VectorXd& u, double l) const override {
    ++evaluations;
    return Circle::evaluate(u, l);
  }
};

TEST(Continuation, CubicPredictorNeedsFewerNewtonIterationsThanTheTangent) {
  // At step 0.1 the tangent line misses the unit circle by 1 - cos(0.1) ~ 5e-3, which takes four
  // evaluations to bring below the tolerance; the cubic through the last two points misses it by O(1e-6)
  // and needs at most three (the last one confirming). The first step has only the tangent.
  Options o;
  o.ds = 0.1;
  o.ds_max = 0.1;
  o.max_points = 12;
  o.detect_folds = false;
  o.detect_branch_points = false;
  const CountingCircle circle;
  const Branch b = trace(circle, vec({1.0}), 0.0, vec({0.0, 1.0}), o);
  ASSERT_EQ(b.points.size(), 12u);
  EXPECT_EQ(b.points[1].newton_iterations, 4);
  for (std::size_t i = 2; i < b.points.size(); ++i) EXPECT_LE(b.points[i].newton_iterations, 3) << i;
  // Every evaluation belongs to a Newton iteration, the start's included (one: it is on the circle): none is
  // spent re-evaluating the accepted point.
  EXPECT_EQ(b.points[0].newton_iterations, 1);
  int iterations = 0;
  for (const Point& p : b.points) iterations += p.newton_iterations;
  EXPECT_EQ(circle.evaluations, iterations);
  // An accepted point is within the Newton tolerance 1e-13 of the curve: |F| <= |grad F| 1e-13 = 2e-13.
  for (const Point& p : b.points) EXPECT_LT(std::abs(p.u(0) * p.u(0) + p.lambda * p.lambda - 1.0), 3e-13);
}

TEST(Continuation, TrivialStateBranchPointsFromBorderedDeterminant) {
  Options o;
  o.ds = 0.3;
  o.lambda_max = 3.0;
  const Branch b = trace(TwoPitchforks{}, vec({0.0, 0.0}), 0.1, vec({0.0, 0.0, 1.0}), o);
  EXPECT_EQ(b.stop, StopReason::LambdaMax);
  EXPECT_DOUBLE_EQ(b.points.back().lambda, 3.0);
  const auto bps = of_type(b, SpecialType::BranchPoint);
  ASSERT_EQ(bps.size(), 2u);
  EXPECT_NEAR(bps[0].point.lambda, 1.0, 1e-13);
  EXPECT_NEAR(bps[1].point.lambda, 2.0, 1e-13);
  EXPECT_LT(bps[0].after, bps[1].after + 1);
  EXPECT_TRUE(of_type(b, SpecialType::Fold).empty());
}

TEST(Continuation, SecondaryBranchPointOnACurvedBranch) {
  // On the branch lambda = 1 + u_1^2 (u_2 = 0) the second pitchfork bifurcates where lambda = 2, u_1 = 1:
  // the bordered determinant changes sign there and nowhere else, and the branch has no fold.
  Options o;
  o.lambda_max = 5.0;
  const Branch b = trace(TwoPitchforks{}, vec({0.5, 0.0}), 1.25, vec({1.0, 0.0, 1.0}), o);
  EXPECT_EQ(b.stop, StopReason::LambdaMax);
  for (const Point& p : b.points) EXPECT_NEAR(p.lambda, 1.0 + p.u(0) * p.u(0), 1e-11);
  EXPECT_TRUE(of_type(b, SpecialType::Fold).empty());
  const auto bps = of_type(b, SpecialType::BranchPoint);
  ASSERT_EQ(bps.size(), 1u);
  EXPECT_NEAR(bps[0].point.lambda, 2.0, 1e-12);
  EXPECT_NEAR(bps[0].point.u(0), 1.0, 1e-12);
}

TEST(Continuation, CollapsedStepIsAConvergenceErrorWithDiagnosis) {
  Options o;
  o.ds = 0.1;
  o.ds_min = 1e-6;
  try {
    trace(BrokenLine{}, vec({0.0}), 0.0, vec({1.0, 1.0}), o);
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ds_min"), std::string::npos) << what;
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  }
}

// The circle's right half only: a point past the fold (u < 0) is not admissible.
struct RightHalfCircle : Circle {
  bool admissible(const Eigen::VectorXd& u, double) const override { return u(0) >= 0.0; }
};

TEST(Continuation, PointsThatAreNotAdmissibleAreRejectedAndTheStepShrinks) {
  Options o;
  o.ds = 0.1;
  o.ds_min = 1e-6;
  o.detect_folds = false;
  std::vector<Point> seen;
  try {
    trace(RightHalfCircle{}, vec({1.0}), 0.0, vec({0.0, 1.0}), o, [&](const Point& p) { seen.push_back(p); });
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("not admissible"), std::string::npos) << e.what();
  }
  // Every accepted point is on the right half, and the tracer got to within a few ds_min of the fold at
  // (u, lambda) = (0, 1) (in arclength) before the step collapsed.
  ASSERT_FALSE(seen.empty());
  for (const Point& p : seen) EXPECT_GE(p.u(0), 0.0);
  EXPECT_LT(std::abs(std::atan2(seen.back().lambda, seen.back().u(0)) - M_PI / 2), 1e-5);
}

TEST(Continuation, InconsistentSizesAreInputErrors) {
  EXPECT_THROW(trace(Circle{}, vec({1.0, 0.0}), 0.0, vec({0.0, 1.0}), Options{}), InputError);
  EXPECT_THROW(trace(Circle{}, vec({1.0}), 0.0, vec({0.0, 0.0}), Options{}), InputError);
  Options bad;
  bad.ds_min = 1.0;
  bad.ds_max = 0.1;
  EXPECT_THROW(trace(Circle{}, vec({1.0}), 0.0, vec({0.0, 1.0}), bad), InputError);
}

TEST(Continuation, StartFarFromTheCurveIsAConvergenceError) {
  // u^2 + lambda^2 = 1 has no point on the line lambda = 2.
  EXPECT_THROW(trace(Circle{}, vec({0.0}), 2.0, vec({0.0, 1.0}), Options{}), ConvergenceError);
}

}  // namespace
}  // namespace helicoseir::continuation
