#include "continuation/BifurcationDiagram.hpp"

#include <algorithm>
#include <cmath>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "continuation/HelicoseirProblems.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir::continuation {

namespace {

// The vertical state is traced from alpha = 1/4 (q = 1), well below the first branch point.
constexpr double kVerticalStart = 1.0;
// Free-end radius of the first point of a switched branch: the linear mode of that amplitude, where the
// nonlinear correction (relative O(y^2)) is far below the corrector's tolerance for the node count.
constexpr double kSeedRadius = 1e-3;

Options vertical_options(const DiagramSettings& s) {
  Options o;
  o.ds = 1.0;  // branch points are about pi apart in q (see VerticalStateProblem)
  o.ds_max = 1.0;
  o.lambda_max = VerticalStateProblem::parameter(s.alpha_max);
  o.detect_folds = false;  // the vertical state is a straight line in (tau0, q)
  return o;
}

Options mode_options(const DiagramSettings& s, double alpha_start) {
  Options o;
  o.ds = 0.02;
  o.ds_min = 1e-9;
  o.ds_max = 0.1;  // also the resolution of the drawn curves
  o.lambda_max = ModeBranchProblem::parameter(s.alpha_max);
  for (const double a : s.labels) {
    if (a > alpha_start) o.labels.push_back(ModeBranchProblem::parameter(a));
  }
  return o;
}

class DiagramBuilder {
 public:
  DiagramBuilder(const DiagramSettings& s, const DiagramProgress& progress)
      : settings_(s), solver_(s.shooting), progress_(progress) {}

  BifurcationDiagram build();

 private:
  std::vector<double> trace_vertical_state();
  void trace_mode(int mode, double alpha_n);
  shooting::Equilibrium labelled(int mode, double alpha, double tau0_guess) const;
  shooting::Equilibrium vertical(double alpha) const;
  void report(const std::string& message) const {
    if (progress_) progress_(message);
  }

  const DiagramSettings& settings_;
  const shooting::ShootingSolver solver_;
  const DiagramProgress& progress_;
  BifurcationDiagram diagram_;
};

shooting::Equilibrium DiagramBuilder::vertical(double alpha) const { return solver_.summarize(0.0, alpha); }

std::vector<double> DiagramBuilder::trace_vertical_state() {
  const VerticalStateProblem problem(solver_);
  DiagramBranch branch;
  const Branch b = trace(problem, Eigen::VectorXd::Zero(1), kVerticalStart, Eigen::Vector2d(0.0, 1.0),
                         vertical_options(settings_), [&](const Point& p) {
                           branch.points.push_back({problem.equilibrium(p), p.step, p.newton_iterations});
                           report("vertical state: alpha = " + format_number(VerticalStateProblem::alpha(p.lambda)));
                         });
  diagram_.branches.push_back(std::move(branch));
  std::vector<double> critical;
  for (const SpecialPoint& sp : b.special_points) {
    const double alpha = VerticalStateProblem::alpha(sp.point.lambda);
    critical.push_back(alpha);
    shooting::Equilibrium e = vertical(alpha);
    e.mode = static_cast<int>(critical.size());
    diagram_.special_points.push_back({SpecialType::BranchPoint, e.mode, e});
  }
  if (static_cast<int>(critical.size()) < settings_.last_mode) {
    throw ConvergenceError("the vertical state traced to alpha = " + format_number(settings_.alpha_max) + " shows " +
                           std::to_string(critical.size()) + " branch points, fewer than mode " +
                           std::to_string(settings_.last_mode) + " needs; try a tighter shooting tolerance");
  }
  return critical;
}

shooting::Equilibrium DiagramBuilder::labelled(int mode, double alpha, double tau0_guess) const {
  shooting::Equilibrium e = solver_.refine(alpha, tau0_guess, settings_.shape_samples);
  if (e.mode != mode) {
    throw ConvergenceError("the labelled point at alpha = " + format_number(alpha) + " refined onto mode " +
                           std::to_string(e.mode) + " instead of mode " + std::to_string(mode) +
                           "; try a smaller continuation step");
  }
  return e;
}

void DiagramBuilder::trace_mode(int mode, double alpha_n) {
  const ModeBranchProblem problem(solver_);
  // Branch switching: the branch leaves the vertical state along (alpha, tau0) = (0, 1), so the first
  // point is sought on the line y = kSeedRadius, seeded by the linear mode of that free-end radius.
  const Eigen::VectorXd seed = Eigen::VectorXd::Constant(1, kSeedRadius);
  const double p_n = ModeBranchProblem::parameter(alpha_n);
  Options options = mode_options(settings_, alpha_n);
  DiagramBranch branch{mode, {{vertical(alpha_n), 0.0, 0}}};
  branch.points.front().equilibrium.mode = mode;
  const auto observe = [&](const Point& p) {
    const double alpha = ModeBranchProblem::alpha(p.lambda);
    shooting::Equilibrium e = problem.equilibrium(p);
    if (e.mode != mode || !(p.u(0) > 0.0)) {
      throw ConvergenceError("the branch switched at the branch point alpha_" + std::to_string(mode) + " = " +
                             format_number(alpha_n) + " reached an equilibrium with free-end radius " +
                             format_number(p.u(0)) + " and " + std::to_string(e.mode - 1) +
                             " nodes at alpha = " + format_number(alpha) + " instead of mode " + std::to_string(mode) +
                             " (" + std::to_string(mode - 1) + " nodes); it did not stay on the mode-" +
                             std::to_string(mode) + " branch; try a smaller continuation step");
    }
    branch.points.push_back({e, p.step, p.newton_iterations});
    report("mode " + std::to_string(mode) + ": alpha = " + format_number(alpha) +
           ", y_free = " + format_number(e.y_free));
  };
  const Branch b = trace(problem, seed, p_n, Eigen::Vector2d(1.0, 0.0), options, observe);
  if (b.stop != StopReason::LambdaMax) {
    throw ConvergenceError("the mode-" + std::to_string(mode) + " branch stopped at alpha = " +
                           format_number(ModeBranchProblem::alpha(b.points.back().lambda)) + " before alpha_max = " +
                           format_number(settings_.alpha_max) + " after " + std::to_string(b.points.size()) +
                           " points; try a larger step");
  }
  // Labels between the branch point and the first traced point (within O(kSeedRadius^2) of alpha_n):
  // the amplitude grows like sqrt(alpha - alpha_n) there.
  const shooting::Equilibrium& first = branch.points[1].equilibrium;
  for (const double a : settings_.labels) {
    if (a > alpha_n && a <= first.alpha) {
      const double guess = first.tau_free * std::sqrt((a - alpha_n) / (first.alpha - alpha_n));
      diagram_.special_points.push_back({SpecialType::Label, mode, labelled(mode, a, guess)});
    }
  }
  for (const SpecialPoint& sp : b.special_points) {
    const double alpha = ModeBranchProblem::alpha(sp.point.lambda);
    const double tau0 = ModeBranchProblem::tau_free(sp.point.u(0), sp.point.lambda);
    if (sp.type == SpecialType::Label) {
      // Refined at the user's value itself, not at its image through log and exp.
      const double exact = *std::find_if(settings_.labels.begin(), settings_.labels.end(),
                                         [&](double a) { return ModeBranchProblem::parameter(a) == sp.label; });
      diagram_.special_points.push_back({sp.type, mode, labelled(mode, exact, exact * sp.point.u(0))});
    } else {
      diagram_.special_points.push_back({sp.type, mode, solver_.describe(tau0, alpha, settings_.shape_samples)});
    }
  }
  diagram_.branches.push_back(std::move(branch));
}

BifurcationDiagram DiagramBuilder::build() {
  validate(settings_);
  const std::vector<double> critical = trace_vertical_state();
  for (int mode = settings_.first_mode; mode <= settings_.last_mode; ++mode) trace_mode(mode, critical[mode - 1]);
  return std::move(diagram_);
}

}  // namespace

void validate(const DiagramSettings& s) {
  if (s.first_mode < 1 || s.last_mode < s.first_mode || s.last_mode > 60) {
    throw InputError("modes " + std::to_string(s.first_mode) + "-" + std::to_string(s.last_mode) +
                     " are not a valid range: need 1 <= first <= last <= 60");
  }
  const double needed = linear::critical_alpha(s.last_mode);
  if (!(s.alpha_max > needed && s.alpha_max <= kMaxDiagramAlpha)) {
    throw InputError("alpha-max = " + format_number(s.alpha_max) + " is out of range: mode " +
                     std::to_string(s.last_mode) + " needs alpha-max in (alpha_" + std::to_string(s.last_mode) + " = " +
                     format_number(needed) + ", " + format_number(kMaxDiagramAlpha) + "]");
  }
  const double lowest = linear::critical_alpha(s.first_mode);
  for (const double a : s.labels) {
    if (!(a > lowest && a <= s.alpha_max)) {
      throw InputError("labelled alpha " + format_number(a) + " is out of range: need alpha_" +
                       std::to_string(s.first_mode) + " = " + format_number(lowest) + " < alpha <= alpha-max = " +
                       format_number(s.alpha_max) + " (no requested mode exists below alpha_" +
                       std::to_string(s.first_mode) + ")");
    }
  }
  if (s.shape_samples < 2 || s.shape_samples > 100000) {
    throw InputError("shape samples " + std::to_string(s.shape_samples) + " out of range: need 2 to 100000");
  }
}

std::string type_code(SpecialType type) {
  switch (type) {
    case SpecialType::BranchPoint: return "BP";
    case SpecialType::Fold: return "LP";
    case SpecialType::Label: return "UZ";
  }
  return "";
}

int BifurcationDiagram::point_count() const {
  int n = 0;
  for (const DiagramBranch& b : branches) n += static_cast<int>(b.points.size());
  return n;
}

BifurcationDiagram compute_diagram(const DiagramSettings& settings, const DiagramProgress& progress) {
  return DiagramBuilder(settings, progress).build();
}

}  // namespace helicoseir::continuation
