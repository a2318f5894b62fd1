#include "continuation/Continuation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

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

struct Event {
  EventKind kind;
  double label = 0.0;
  double s = 0.0;
  Point point;
};

class Tracer {
 public:
  Tracer(const Problem& problem, const Options& options) : problem_(problem), options_(options) {}

  Branch run(const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction, const Observer& observer);

 private:
  Correction correct(const Eigen::VectorXd& base, const Eigen::VectorXd& direction, double s) const;
  Point finish(const Eigen::VectorXd& x, const Eigen::VectorXd& direction) const;
  bool acceptable(const Point& from, const Correction& c) const;
  std::vector<Event> detect(const Point& p, const Point& q, double h) const;
  Event locate(EventKind kind, double label, const Point& p, const Point& q, double h) const;
  double test(EventKind kind, double label, const Point& point) const;
  [[noreturn]] void stalled(const Point& at, double ds, const Correction& last) const;

  const Problem& problem_;
  const Options& options_;
};

Correction Tracer::correct(const Eigen::VectorXd& base, const Eigen::VectorXd& direction, double s) const {
  const Eigen::Index n = base.size() - 1;
  const Eigen::VectorXd predicted = base + s * direction;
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
    rhs << -f.residual, -direction.dot(x - predicted);
    const Eigen::VectorXd dx = bordered(f, direction).partialPivLu().solve(rhs);
    if (!dx.allFinite()) {
      c.failure = "the bordered Jacobian is singular";
      return c;
    }
    x += dx;
    if (dx.cwiseAbs().maxCoeff() <= options_.newton_tolerance * std::max(1.0, x.cwiseAbs().maxCoeff())) {
      c.point = finish(x, direction);
      if (!c.point) c.failure = "F is not finite at the converged point";
      return c;
    }
  }
  --c.iterations;
  std::ostringstream why;
  why << "Newton did not converge in " << c.iterations << " iterations (max |F| " << residual << ")";
  c.failure = why.str();
  return c;
}

Point Tracer::finish(const Eigen::VectorXd& x, const Eigen::VectorXd& direction) const {
  const Eigen::Index n = x.size() - 1;
  Point p;
  p.u = x.head(n);
  p.lambda = x(n);
  const Evaluation f = problem_.evaluate(p.u, p.lambda);
  // The tangent solves [F_u F_lambda; d^T] t = e_{n+1}: t . d > 0 keeps the orientation of d.
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n + 1);
  e(n) = 1.0;
  p.tangent = bordered(f, direction).partialPivLu().solve(e).normalized();
  p.residual_norm = f.residual.cwiseAbs().maxCoeff();
  p.branch_test = problem_.branch_test(p.u, p.lambda, f, p.tangent);
  return p;
}

bool Tracer::acceptable(const Point& from, const Correction& c) const {
  if (!c.point || !c.point->tangent.allFinite() || !std::isfinite(c.point->branch_test)) return false;
  // A sharp turn means the corrector landed on another curve (typically across a branch point).
  return from.tangent.dot(c.point->tangent) >= std::cos(options_.max_turn);
}

double Tracer::test(EventKind kind, double label, const Point& point) const {
  switch (kind) {
    case EventKind::Fold: return point.fold_test();
    case EventKind::BranchPoint: return point.branch_test;
    case EventKind::Label: return point.lambda - label;
    case EventKind::LambdaMax: return point.lambda - options_.lambda_max;
    case EventKind::LambdaMin: return point.lambda - options_.lambda_min;
  }
  return 0.0;
}

// Illinois (modified regula falsi) in the arclength s in (0, h) from p, every trial point corrected.
Event Tracer::locate(EventKind kind, double label, const Point& p, const Point& q, double h) const {
  const Eigen::VectorXd base = join(p);
  double a = 0.0, ga = test(kind, label, p);
  double b = h, gb = test(kind, label, q);
  Event best{kind, label, h, q};
  double best_g = std::abs(gb);
  int retained = 0;  // which end was kept last time: -1 left, +1 right
  double previous_s = h;
  for (int it = 0; it < 100 && best_g > 0.0; ++it) {
    double s = (a * gb - b * ga) / (gb - ga);
    if (!(s > a && s < b)) s = 0.5 * (a + b);
    const Correction c = correct(base, p.tangent, s);
    if (!c.point) stalled(p, s, c);
    const double g = test(kind, label, *c.point);
    if (std::abs(g) < best_g) {
      best = {kind, label, s, *c.point};
      best_g = std::abs(g);
    }
    if ((g > 0.0) == (gb > 0.0)) {
      b = s;
      gb = g;
      if (retained == -1) ga *= 0.5;
      retained = -1;
    } else {
      a = s;
      ga = g;
      if (retained == +1) gb *= 0.5;
      retained = +1;
    }
    if (b - a <= 1e-14 * h || std::abs(s - previous_s) <= 1e-15 * h) break;
    previous_s = s;
  }
  best.point.step = best.s;
  return best;
}

std::vector<Event> Tracer::detect(const Point& p, const Point& q, double h) const {
  std::vector<Event> events;
  auto check = [&](EventKind kind, double label) {
    const double gp = test(kind, label, p);
    const double gq = test(kind, label, q);
    if ((gp < 0.0 && gq >= 0.0) || (gp > 0.0 && gq <= 0.0)) events.push_back(locate(kind, label, p, q, h));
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
      << (last.failure.empty() ? "the tangent turned by more than max_turn = " + std::to_string(options_.max_turn)
                               : last.failure)
      << "; try a smaller ds_max or ds_min, or a looser Newton tolerance";
  throw ConvergenceError(msg.str());
}

Branch Tracer::run(const Eigen::VectorXd& u0, double lambda0, const Eigen::VectorXd& direction,
                   const Observer& observer) {
  Branch branch;
  const Correction start = correct(join(u0, lambda0), direction.normalized(), 0.0);
  if (!start.point) {
    std::ostringstream msg;
    msg << "the continuation start at lambda = " << lambda0 << " is not near a solution: " << start.failure;
    throw ConvergenceError(msg.str());
  }
  branch.points.push_back(*start.point);
  if (observer) observer(branch.points.back());
  double ds = std::clamp(std::abs(options_.ds), options_.ds_min, options_.ds_max);
  int special = 0;
  while (static_cast<int>(branch.points.size()) < options_.max_points) {
    const Point p = branch.points.back();
    const Correction c = correct(join(p), p.tangent, ds);
    if (!acceptable(p, c)) {
      ds *= 0.5;
      if (ds < options_.ds_min) stalled(p, ds, c);
      continue;
    }
    Point q = *c.point;
    q.step = ds;
    q.newton_iterations = c.iterations;
    for (Event& e : detect(p, q, ds)) {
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
