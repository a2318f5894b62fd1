#pragma once
// Pseudo-arclength continuation of the solution curves of F(u, lambda) = 0, u in R^n, lambda scalar.
//
// A branch is traced point by point: the next point lies on the hyperplane t . (x - x_last) = s, t the unit
// tangent of the curve in (u, lambda) at the last point; the cubic through the last two points (the tangent
// line at the first) predicts it there, and Newton corrects it on that hyperplane (the bordered system
// [F_u F_lambda; t^T]), which stays regular at folds where F_u alone is singular. The step adapts: it grows
// after fast Newton convergence and halves after a failure (no convergence, a sharp turn, or a point the
// problem declares not admissible); each point records the step that reached it.
//
// Special points are detected by sign changes of test functions between consecutive points and then
// located inside the step, predicted by the cubic Hermite interpolant of the two points:
//   - folds (LP): the lambda component of the tangent changes sign;
//   - branch points (BP): Problem::branch_test changes sign;
//   - labels (UZ) and the end lambda_max / lambda_min: lambda crosses the value.
// Test-function zeros are found by TOMS 748 in the step's parameter, every trial point corrected onto the
// curve; a lambda crossing is corrected directly on the hyperplane lambda = value.
//
// Usage:
//   MyProblem problem;                   // derives from continuation::Problem
//   continuation::Options options;
//   options.lambda_max = 2.0;
//   continuation::Branch b = continuation::trace(problem, u0, lambda0, direction, options);
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <vector>

namespace helicoseir::continuation {

// F and its Jacobians at one point.
struct Evaluation {
  Eigen::VectorXd residual;         // F(u, lambda), size n
  Eigen::MatrixXd jacobian_u;       // dF/du, n x n
  Eigen::VectorXd jacobian_lambda;  // dF/dlambda, size n
};

// The evaluation of a scalar problem, F, F_u and F_lambda all 1 x 1.
inline Evaluation scalar_evaluation(double f, double f_u, double f_lambda) {
  return {Eigen::VectorXd::Constant(1, f), Eigen::MatrixXd::Constant(1, 1, f_u), Eigen::VectorXd::Constant(1, f_lambda)};
}

class Problem {
 public:
  virtual ~Problem() = default;
  virtual int dimension() const = 0;
  // May return non-finite values where F is undefined: the corrector then rejects the trial point.
  virtual Evaluation evaluate(const Eigen::VectorXd& u, double lambda) const = 0;
  // A scalar whose sign change marks a branch point between two points. The default is the determinant
  // of the bordered Jacobian [F_u F_lambda; tangent^T]: it vanishes at simple branch points but not at
  // folds. Problems with a cheaper or better-conditioned test (e.g. det F_u on a trivial branch) override.
  virtual double branch_test(const Eigen::VectorXd& u, double lambda, const Evaluation& f,
                             const Eigen::VectorXd& tangent) const;
  // An invariant of the traced branch at a corrected point, e.g. a node count that is constant along it.
  // A point that breaks it lies on another curve: it is rejected like a sharp turn and the step retried
  // halved, which keeps the tracer on its branch where other branches pass closer than a step.
  virtual bool admissible(const Eigen::VectorXd& /*u*/, double /*lambda*/) const { return true; }
};

struct Options {
  double ds = 0.05;        // initial arclength step; its sign is ignored (the direction gives the way)
  double ds_min = 1e-8;    // a failure below this step ends the run with ConvergenceError
  double ds_max = 0.5;
  double growth = 1.5;     // step factor after fast convergence
  int fast_iterations = 4;           // Newton iterations (with the last, confirming one) that count as fast
  int max_newton_iterations = 10;
  // On max |Newton step| in (u, lambda), relative to max(1, max |x|): a point is accepted at the iterate
  // whose next Newton step would be below it, so it is within about this distance of the curve.
  double newton_tolerance = 1e-13;
  double max_turn = 0.35;            // largest angle (rad) between consecutive tangents; guards branch jumps
  double lambda_min = -std::numeric_limits<double>::infinity();
  double lambda_max = std::numeric_limits<double>::infinity();
  int max_points = 10000;
  int max_special_points = std::numeric_limits<int>::max();  // folds and branch points, not labels
  bool detect_folds = true;
  bool detect_branch_points = true;
  std::vector<double> labels;        // lambda values located as UZ points
};

struct Point {
  Eigen::VectorXd u;
  double lambda = 0.0;
  Eigen::VectorXd tangent;   // unit tangent in (u, lambda), oriented along the tracing direction
  double step = 0.0;         // arclength step from the previous point (0 for the first)
  int newton_iterations = 0;
  double residual_norm = 0.0;  // max |F| at the point
  double branch_test = 0.0;
  double fold_test() const { return tangent(tangent.size() - 1); }
};

enum class SpecialType { BranchPoint, Fold, Label };

struct SpecialPoint {
  SpecialType type;
  Point point;
  double label = 0.0;      // the requested lambda (labels only)
  std::size_t after = 0;   // index in Branch::points of the point before it
};

enum class StopReason { LambdaMax, LambdaMin, MaxPoints, SpecialPoints };

struct Branch {
  std::vector<Point> points;
  std::vector<SpecialPoint> special_points;
  StopReason stop = StopReason::MaxPoints;
};

// Called with every accepted point.
using Observer = std::function<void(const Point&)>;

// Traces the branch through (u0, lambda0), first corrected onto the curve on the hyperplane through it
// orthogonal to `direction` (size n + 1, any length), then followed along `direction`. Throws
// ConvergenceError when the step falls below ds_min, and InputError for inconsistent sizes or options.
Branch trace(const Problem& problem, const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction,
             const Options& options, const Observer& observer = {});

}  // namespace helicoseir::continuation
