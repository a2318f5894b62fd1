#include "continuation/Continuation.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <boost/math/tools/toms748_solve.hpp>

#include "common/Errors.hpp"

namespace helicoseir::continuation {

namespace {

Eigen::VectorXd join(const Eigen::VectorXd& u, double lambda) {
  Eigen::VectorXd x(u.size() + 1);
  x << u, lambda;
  return x;
}

Eigen::VectorXd join(const Point& p) { return join(p.u, p.lambda); }

Eigen::MatrixXd bordered(const Evaluation& f, const Eigen::VectorXd& border) {
  const Eigen::Index n = f.residual.size();
  Eigen::MatrixXd a(n + 1, n + 1);
  a.topLeftCorner(n, n) = f.jacobian_u;
  a.topRightCorner(n, 1) = f.jacobian_lambda;
  a.bottomRows(1) = border.transpose();
  return a;
}

bool finite(const Evaluation& f) {
  return f.residual.allFinite() && f.jacobian_u.allFinite() && f.jacobian_lambda.allFinite();
}

// Outcome of one corrector run: the point, or why it failed (for the diagnosis when the step collapses).
struct Correction {
  std::optional<Point> point;
  int iterations = 0;
  std::string failure;
};

enum class EventKind { Fold, BranchPoint, Label, LambdaMax, LambdaMin };

bool crosses_lambda(EventKind kind) {
  return kind == EventKind::Label || kind == EventKind::LambdaMax || kind == EventKind::LambdaMin;
}

struct Event {
  EventKind kind;
  double label = 0.0;
  double s = 0.0;
  Point point;
};

// The cubic Hermite interpolant of the curve between consecutive points p and q, in the parameter
// sigma = p.tangent . (x - x_p), which runs from 0 to h: it predicts points inside a step to O(h^4), so
// that locating a special point costs one or two Newton iterations per trial instead of three or four.
class StepInterpolant {
 public:
  StepInterpolant(const Point& p, const Point& q)
      : xp_(join(p)),
        xq_(join(q)),
        h_(p.tangent.dot(xq_ - xp_)),
        dp_(h_ * p.tangent),
        dq_(h_ / p.tangent.dot(q.tangent) * q.tangent) {}

  double length() const { return h_; }

  Eigen::VectorXd operator()(double sigma) const {
    const double t = sigma / h_, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * xp_ + (t3 - 2 * t2 + t) * dp_ + (3 * t2 - 2 * t3) * xq_ + (t3 - t2) * dq_;
  }

  // Where the interpolant's lambda crosses `lambda` (between the ends, which bracket it).
  double crossing(double lambda) const {
    const Eigen::Index n = xp_.size() - 1;
    const auto g = [&](double sigma) { return (*this)(sigma)(n) - lambda; };
    std::uintmax_t iterations = 60;
    const auto [a, b] = boost::math::tools::toms748_solve(g, 0.0, h_, xp_(n) - lambda, xq_(n) - lambda,
                                                          boost::math::tools::eps_tolerance<double>(), iterations);
    return 0.5 * (a + b);
  }

 private:
  Eigen::VectorXd xp_, xq_;
  double h_;
  Eigen::VectorXd dp_, dq_;
};

class Tracer {
 public:
  Tracer(const Problem& problem, const Options& options) : problem_(problem), options_(options) {}

  Branch run(const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction, const Observer& observer);

 private:
  Eigen::VectorXd predict(const std::vector<Point>& points, double ds) const;
  Correction correct(const Eigen::VectorXd& predicted, const Eigen::VectorXd& normal) const;
  Point finish(const Eigen::VectorXd& x, const Evaluation& f, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) const;
  bool acceptable(const Point& from, const Correction& c) const;
  std::vector<Event> detect(const Point& p, const Point& q) const;
  Event locate(EventKind kind, double label, const Point& p, const Point& q) const;
  std::optional<Event> locate_crossing(EventKind kind, double label, const Point& p, const Point& q) const;
  double test(EventKind kind, double label, const Point& point) const;
  double target(EventKind kind, double label) const;
  [[noreturn]] void stalled(const Point& at, double ds, const Correction& last) const;

  const Problem& problem_;
  const Options& options_;
};

// The next point at step ds from the last: the cubic through the last two points, extrapolated one step,
// is off the curve by O(ds^4) instead of the tangent line's O(ds^2), which saves a Newton iteration in
// about a third of the steps. The first step has only the tangent.
Eigen::VectorXd Tracer::predict(const std::vector<Point>& points, double ds) const {
  const Point& p = points.back();
  const Eigen::VectorXd on_tangent = join(p) + ds * p.tangent;
  if (points.size() < 2) return on_tangent;
  const Point& previous = points[points.size() - 2];
  const StepInterpolant curve(previous, p);
  const Eigen::VectorXd x = curve(curve.length() + ds * previous.tangent.dot(p.tangent));
  // Onto the corrector's hyperplane p.tangent . (x - x_p) = ds, so that the step is exactly ds.
  return x + p.tangent.dot(on_tangent - x) * p.tangent;
}

// Newton on F = 0 and normal . (x - predicted) = 0. The accepted point is the iterate whose Newton
// correction is below the tolerance: F, the tangent and the test functions are those of its own
// evaluation, so no extra evaluation is spent on an iterate that would move it by less than the tolerance.
Correction Tracer::correct(const Eigen::VectorXd& predicted, const Eigen::VectorXd& normal) const {
  const Eigen::Index n = predicted.size() - 1;
  Eigen::VectorXd x = predicted;
  Correction c;
  double residual = 0.0;
  for (c.iterations = 1; c.iterations <= options_.max_newton_iterations; ++c.iterations) {
    const Evaluation f = problem_.evaluate(x.head(n), x(n));
    if (!finite(f)) {
      c.failure = "F or its Jacobian is not finite";
      return c;
    }
    residual = f.residual.cwiseAbs().maxCoeff();
    Eigen::VectorXd rhs(n + 1);
    rhs << -f.residual, -normal.dot(x - predicted);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu = bordered(f, normal).partialPivLu();
    const Eigen::VectorXd dx = lu.solve(rhs);
    if (!dx.allFinite()) {
      c.failure = "the bordered Jacobian is singular";
      return c;
    }
    if (dx.cwiseAbs().maxCoeff() <= options_.newton_tolerance * std::max(1.0, x.cwiseAbs().maxCoeff())) {
      c.point = finish(x, f, lu);
      return c;
    }
    x += dx;
  }
  --c.iterations;
  std::ostringstream why;
  why << "Newton did not converge in " << c.iterations << " iterations (max |F| " << residual << ")";
  c.failure = why.str();
  return c;
}

Point Tracer::finish(const Eigen::VectorXd& x, const Evaluation& f,
                     const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) const {
  const Eigen::Index n = x.size() - 1;
  Point p;
  p.u = x.head(n);
  p.lambda = x(n);
  // The tangent solves [F_u F_lambda; normal^T] t = e_{n+1}: t . normal > 0 keeps the orientation.
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n + 1);
  e(n) = 1.0;
  p.tangent = lu.solve(e).normalized();
  p.residual_norm = f.residual.cwiseAbs().maxCoeff();
  p.branch_test = problem_.branch_test(p.u, p.lambda, f, p.tangent);
  return p;
}

bool Tracer::acceptable(const Point& from, const Correction& c) const {
  if (!c.point || !c.point->tangent.allFinite() || !std::isfinite(c.point->branch_test)) return false;
  // A sharp turn means the corrector landed on another curve (typically across a branch point).
  return from.tangent.dot(c.point->tangent) >= std::cos(options_.max_turn) &&
         problem_.admissible(c.point->u, c.point->lambda);
}

double Tracer::target(EventKind kind, double label) const {
  switch (kind) {
    case EventKind::LambdaMax: return options_.lambda_max;
    case EventKind::LambdaMin: return options_.lambda_min;
    default: return label;
  }
}

double Tracer::test(EventKind kind, double label, const Point& point) const {
  switch (kind) {
    case EventKind::Fold: return point.fold_test();
    case EventKind::BranchPoint: return point.branch_test;
    default: return point.lambda - target(kind, label);
  }
}

// A lambda crossing is the point of the curve on the hyperplane lambda = target itself: one correction
// from the interpolated prediction. It fails only where that hyperplane is tangent to the curve (a fold
// at the target), and the caller then falls back to root finding in the arclength.
std::optional<Event> Tracer::locate_crossing(EventKind kind, double label, const Point& p, const Point& q) const {
  const Eigen::Index n = p.u.size();
  const StepInterpolant curve(p, q);
  const double lambda = target(kind, label);
  const double sigma = curve.crossing(lambda);
  Eigen::VectorXd predicted = curve(sigma);
  predicted(n) = lambda;
  Eigen::VectorXd normal = Eigen::VectorXd::Zero(n + 1);
  normal(n) = p.tangent(n) > 0.0 ? 1.0 : -1.0;  // keeps the tangent oriented along the tracing direction
  const Correction c = correct(predicted, normal);
  if (!acceptable(p, c)) return std::nullopt;
  Event e{kind, label, sigma, *c.point};
  e.point.step = sigma;
  return e;
}

// A sign change of a test function is located by TOMS 748 (Alefeld, Potra and Shi) in the interpolant's
// parameter, every trial point corrected onto the curve.
Event Tracer::locate(EventKind kind, double label, const Point& p, const Point& q) const {
  if (crosses_lambda(kind)) {
    if (auto direct = locate_crossing(kind, label, p, q)) return *direct;
  }
  const StepInterpolant curve(p, q);
  const double h = curve.length();
  const double gp = test(kind, label, p), gq = test(kind, label, q);
  // A trial whose Newton distance to the root, |g| / (mean slope of g over the step), is below 1e-14 h
  // is the root: closing the bracket as well would only chase the rounding noise of g.
  const double resolved = 1e-14 * std::abs(gq - gp);
  Event best{kind, label, h, q};
  double best_g = std::abs(gq);
  const auto g = [&](double sigma) {
    const Correction c = correct(curve(sigma), p.tangent);
    if (!c.point) stalled(p, sigma, c);
    const double value = test(kind, label, *c.point);
    if (std::abs(value) < best_g) {
      best = {kind, label, sigma, *c.point};
      best_g = std::abs(value);
    }
    return std::abs(value) <= resolved ? 0.0 : value;
  };
  std::uintmax_t iterations = 100;
  boost::math::tools::toms748_solve(g, 0.0, h, gp, gq, [&](double a, double b) { return b - a <= 1e-14 * h; },
                                    iterations);
  best.point.step = best.s;
  return best;
}

std::vector<Event> Tracer::detect(const Point& p, const Point& q) const {
  std::vector<Event> events;
  auto check = [&](EventKind kind, double label) {
    const double gp = test(kind, label, p);
    const double gq = test(kind, label, q);
    if ((gp < 0.0 && gq >= 0.0) || (gp > 0.0 && gq <= 0.0)) events.push_back(locate(kind, label, p, q));
  };
  if (options_.detect_folds) check(EventKind::Fold, 0.0);
  if (options_.detect_branch_points) check(EventKind::BranchPoint, 0.0);
  for (const double label : options_.labels) check(EventKind::Label, label);
  if (std::isfinite(options_.lambda_max)) check(EventKind::LambdaMax, 0.0);
  if (std::isfinite(options_.lambda_min)) check(EventKind::LambdaMin, 0.0);
  std::sort(events.begin(), events.end(), [](const Event& x, const Event& y) { return x.s < y.s; });
  return events;
}

void Tracer::stalled(const Point& at, double ds, const Correction& last) const {
  std::ostringstream msg;
  msg << "continuation stalled at lambda = " << at.lambda << " (max |u| = " << at.u.cwiseAbs().maxCoeff()
      << "): the corrector failed at step " << ds << " (ds_min = " << options_.ds_min << "); last failure: "
      << (last.failure.empty() ? "the tangent turned by more than max_turn = " + std::to_string(options_.max_turn) +
                                     " or the point was not admissible"
                               : last.failure)
      << "; try a smaller ds_max or ds_min, or a looser Newton tolerance";
  throw ConvergenceError(msg.str());
}

Branch Tracer::run(const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction,
                   const Observer& observer) {
  Branch branch;
  const Correction start = correct(join(u0, lambda0), direction.normalized());
  if (!start.point) {
    std::ostringstream msg;
    msg << "the continuation start at lambda = " << lambda0 << " is not near a solution: " << start.failure;
    throw ConvergenceError(msg.str());
  }
  branch.points.push_back(*start.point);
  branch.points.back().newton_iterations = start.iterations;
  if (observer) observer(branch.points.back());
  double ds = std::clamp(std::abs(options_.ds), options_.ds_min, options_.ds_max);
  int special = 0;
  while (static_cast<int>(branch.points.size()) < options_.max_points) {
    const Point p = branch.points.back();
    const Correction c = correct(predict(branch.points, ds), p.tangent);
    if (!acceptable(p, c)) {
      ds *= 0.5;
      if (ds < options_.ds_min) stalled(p, ds, c);
      continue;
    }
    Point q = *c.point;
    q.step = ds;
    q.newton_iterations = c.iterations;
    for (Event& e : detect(p, q)) {
      const auto terminate = [&](StopReason reason) {
        branch.points.push_back(e.point);
        if (observer) observer(e.point);
        branch.stop = reason;
        return branch;
      };
      if (e.kind == EventKind::LambdaMax) return terminate(StopReason::LambdaMax);
      if (e.kind == EventKind::LambdaMin) return terminate(StopReason::LambdaMin);
      const SpecialType type = e.kind == EventKind::Fold          ? SpecialType::Fold
                               : e.kind == EventKind::BranchPoint ? SpecialType::BranchPoint
                                                                  : SpecialType::Label;
      branch.special_points.push_back({type, e.point, e.label, branch.points.size() - 1});
      if (type != SpecialType::Label && ++special >= options_.max_special_points) {
        return terminate(StopReason::SpecialPoints);
      }
    }
    branch.points.push_back(q);
    if (observer) observer(q);
    if (c.iterations <= options_.fast_iterations) ds = std::min(ds * options_.growth, options_.ds_max);
  }
  branch.stop = StopReason::MaxPoints;
  return branch;
}

void validate(const Problem& problem, const Eigen::VectorXd& u0, const Eigen::VectorXd& direction,
              const Options& o) {
  const int n = problem.dimension();
  if (u0.size() != n || direction.size() != n + 1) {
    throw InputError("continuation start has size " + std::to_string(u0.size()) + " and direction size " +
                     std::to_string(direction.size()) + "; the problem needs " + std::to_string(n) + " and " +
                     std::to_string(n + 1));
  }
  if (!(direction.norm() > 0.0) || !direction.allFinite()) {
    throw InputError("continuation direction must be finite and non-zero");
  }
  if (!(o.ds_min > 0.0 && o.ds_min <= o.ds_max && std::isfinite(o.ds_max))) {
    throw InputError("continuation steps must satisfy 0 < ds_min <= ds_max < inf (got ds_min = " +
                     std::to_string(o.ds_min) + ", ds_max = " + std::to_string(o.ds_max) + ")");
  }
  if (o.max_points < 1) throw InputError("max_points must be >= 1 (got " + std::to_string(o.max_points) + ")");
}

}  // namespace

double Problem::branch_test(const Eigen::VectorXd&, double, const Evaluation& f,
                            const Eigen::VectorXd& tangent) const {
  return bordered(f, tangent).partialPivLu().determinant();
}

Branch trace(const Problem& problem, const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction,
             const Options& options, const Observer& observer) {
  validate(problem, u0, direction, options);
  return Tracer(problem, options).run(u0, lambda0, direction, observer);
}

}  // namespace helicoseir::continuation
