#include "continuation/BifurcationDiagram.hpp"

#include <algorithm>
#include <cmath>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "continuation/HelicoseirProblems.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/NormalForm.hpp"

namespace helicoseir::continuation {

namespace {

// The vertical state is traced from alpha = 1/4 (q = 1), well below the first branch point.
constexpr double kVerticalStart = 1.0;
// The first point of a switched branch is the linear mode with free-end radius kSeedRadius, but with a
// free-end slope tau0 = alpha y of at most kSeedSlope: the nonlinear correction is relative O(tau0^2), and
// at high modes (alpha_31 = 2333) a radius of 1e-3 is already a slope of 2.3, where the corrector jumps
// to another mode. Modes 1 to 5 keep the radius 1e-3 (slope 0.056 at alpha_5).
constexpr double kSeedRadius = 1e-3;
constexpr double kSeedSlope = 0.06;
// Mode n's branch has n - 1 nodes whose features shrink like 1/n: the steps (in y and log alpha) are
// capped at kStepTimesMode / n, at most 0.1 (also the resolution of the drawn curves). From mode 21 on the
// cap saves the steps that the node-count check would reject (modes 1-60 to alpha 1e4: 2575 points;
// 3321 with 1 / n, 2354 but as much time with no cap, spent in rejected steps).
constexpr double kStepTimesMode = 2.0;
// Within this relative distance of alpha_n the direct residual gives the amplitude to about
// 1e-13 / (2 distance) only (worse than 5e-12): labels there are solved by the shooting solver's own
// solve(), which switches to its onset formulation right above alpha_n, so that `diagram --at` and
// `solve` agree there.
constexpr double kNearOnset = 1e-2;

double seed_radius(double alpha_n) { return std::min(kSeedRadius, kSeedSlope / alpha_n); }

bool near_onset(double alpha, double critical) { return alpha / critical - 1.0 < kNearOnset; }

}  // namespace

double onset_alpha(int mode, double alpha_n, double y_free) {
  const double amplitude = y_free / shooting::leading_pitchfork_coefficients(mode).onset_coefficient;
  return alpha_n + amplitude * amplitude;
}

namespace {

Options vertical_options(const DiagramSettings& s) {
  Options o;
  o.ds = 1.0;  // branch points are about pi apart in q (see VerticalStateProblem)
  o.ds_max = 1.0;
  o.lambda_max = VerticalStateProblem::parameter(s.alpha_max);
  o.detect_folds = false;  // the vertical state is a straight line in (tau0, q)
  return o;
}

Options mode_options(const DiagramSettings& s, int mode) {
  Options o;
  o.ds_max = std::min(0.1, kStepTimesMode / mode);
  o.ds = o.ds_max / 5;
  o.ds_min = 1e-9;
  o.lambda_max = ModeBranchProblem::parameter(s.alpha_max);
  const shooting::ContinuumReference continuum;
  const double critical = continuum.critical_alpha(mode);
  for (const double a : s.labels) {
    if (continuum.mode_exists(mode, a) && !near_onset(a, critical)) o.labels.push_back(ModeBranchProblem::parameter(a));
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
  shooting::Equilibrium solved_label(int mode, double alpha) const;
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
                           std::to_string(settings_.last_mode) + " needs: the branch-point detection failed (please report "
                           "the command line)");
  }
  return critical;
}

// Where a mode branch could not be followed, what was reached and what the user can change: the part
// traced so far (when there is one) and the modes below it are within reach of the options.
[[noreturn]] void untraceable(int mode, double alpha_n, double reached, const DiagramSettings& s,
                              const std::string& why) {
  const std::string first = std::to_string(s.first_mode);
  std::string advice;
  if (reached > alpha_n) {
    advice = " --modes " + first + "-" + std::to_string(mode) + " --alpha-max " + format_number(reached) +
             " gives the diagram up to there.";
  }
  if (mode > s.first_mode) {
    advice += " --modes " + first + "-" + std::to_string(mode - 1) + " traces the modes below it to alpha-max " +
              format_number(s.alpha_max) + ".";
  }
  throw ConvergenceError("the mode-" + std::to_string(mode) + " branch, switched at alpha_" + std::to_string(mode) +
                         " = " + format_number(alpha_n) + ", was traced only to alpha = " + format_number(reached) +
                         ": " + why + "." + advice);
}

shooting::Equilibrium DiagramBuilder::labelled(int mode, double alpha, double tau0_guess) const {
  shooting::Equilibrium e = solver_.refine(alpha, tau0_guess, settings_.shape_samples);
  // From scratch if Newton from the continuation's guess went to another mode.
  return e.mode == mode ? e : solved_label(mode, alpha);
}

shooting::Equilibrium DiagramBuilder::solved_label(int mode, double alpha) const {
  try {
    return solver_.solve(alpha, mode, settings_.shape_samples);
  } catch (const ConvergenceError& e) {
    throw ConvergenceError("the labelled point alpha = " + format_number(alpha) + " on mode " + std::to_string(mode) +
                           " cannot be given: " + e.what() + " (or drop " + format_number(alpha) + " from --at)");
  }
}

void DiagramBuilder::trace_mode(int mode, double alpha_n) {
  const ModeBranchProblem problem(solver_, mode);
  // Branch switching: the branch leaves the vertical state along (alpha, tau0) = (0, 1), so the first
  // point is sought on the line y = seed radius, at the alpha the normal form gives for it.
  const Eigen::VectorXd seed = Eigen::VectorXd::Constant(1, seed_radius(alpha_n));
  const double p_start = ModeBranchProblem::parameter(onset_alpha(mode, alpha_n, seed(0)));
  DiagramBranch branch{mode, {{vertical(alpha_n), 0.0, 0}}};
  branch.points.front().equilibrium.mode = mode;
  const auto observe = [&](const Point& p) {
    shooting::Equilibrium e = problem.equilibrium(p);
    if (e.mode != mode || !(p.u(0) > 0.0)) {  // caught and explained below
      throw ConvergenceError("the next point, free-end radius " + format_number(p.u(0)) + " at alpha = " +
                             format_number(e.alpha) + ", has " + std::to_string(e.mode - 1) + " nodes instead of " +
                             std::to_string(mode - 1));
    }
    branch.points.push_back({e, p.step, p.newton_iterations});
    report("mode " + std::to_string(mode) + ": alpha = " + format_number(e.alpha) +
           ", y_free = " + format_number(e.y_free));
  };
  const Branch b = [&] {
    try {
      return trace(problem, seed, p_start, Eigen::Vector2d(1.0, 0.0), mode_options(settings_, mode), observe);
    } catch (const ConvergenceError& e) {
      untraceable(mode, alpha_n, branch.points.back().equilibrium.alpha, settings_, e.what());
    }
  }();
  if (b.stop != StopReason::LambdaMax) {
    untraceable(mode, alpha_n, branch.points.back().equilibrium.alpha, settings_,
                "the continuation ended after " + std::to_string(b.points.size()) + " points");
  }
  // Labels near alpha_n (see kNearOnset), and any below the first traced point, which the tracer cannot see.
  const shooting::ContinuumReference continuum;
  const double critical = continuum.critical_alpha(mode);
  for (const double a : settings_.labels) {
    if (continuum.mode_exists(mode, a) && (near_onset(a, critical) || ModeBranchProblem::parameter(a) <= b.points.front().lambda)) {
      diagram_.special_points.push_back({SpecialType::Label, mode, solved_label(mode, a)});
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
  // Every mode born below the largest alpha-max can be traced.
  if (s.first_mode < 1 || s.last_mode < s.first_mode || s.last_mode > kMaxMode) {
    throw InputError("modes " + std::to_string(s.first_mode) + "-" + std::to_string(s.last_mode) +
                     " are not a valid range: need 1 <= first <= last <= " + std::to_string(kMaxMode) +
                     " (the modes born below alpha = " + format_number(kMaxAlpha) + ")");
  }
  const shooting::ContinuumReference continuum;
  const double needed = continuum.critical_alpha(s.last_mode);
  if (!(continuum.mode_exists(s.last_mode, s.alpha_max) && s.alpha_max <= kMaxAlpha)) {
    throw InputError("alpha-max = " + format_number(s.alpha_max) + " is out of range: mode " +
                     std::to_string(s.last_mode) + " needs alpha-max in (alpha_" + std::to_string(s.last_mode) + " = " +
                     format_number(needed) + ", " + format_number(kMaxAlpha) + "]");
  }
  const double lowest = continuum.critical_alpha(s.first_mode);
  for (const double a : s.labels) {
    if (!(continuum.mode_exists(s.first_mode, a) && a <= s.alpha_max)) {
      throw InputError("labelled alpha " + format_number(a) + " is out of range: need alpha_" +
                       std::to_string(s.first_mode) + " = " + format_number(lowest) + " < alpha <= alpha-max = " +
                       format_number(s.alpha_max) + " (no requested mode exists below alpha_" +
                       std::to_string(s.first_mode) + ")");
    }
  }
  if (s.shape_samples < 2 || s.shape_samples > kMaxSamples) {
    throw InputError("shape samples " + std::to_string(s.shape_samples) + " out of range: need 2 to " +
                     std::to_string(kMaxSamples));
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
