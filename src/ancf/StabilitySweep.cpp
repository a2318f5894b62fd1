#include "ancf/StabilitySweep.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "lumped/LumpedChainModel.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::ancf {

namespace {

// Steps of the continuation along the branch that reaches a single point where Newton fails from its own
// start (the sweeps of modes 1-5 to alpha = 200 converge at every point with 25 per branch).
constexpr int kContinuationPoints = 25;

double alpha_at(const BranchStability& b, double alpha_max, int i, int points) {
  if (i == points) return alpha_max;  // exactly, so that a single point can be reached by a sweep
  return b.alpha_start + (alpha_max - b.alpha_start) * static_cast<double>(i) / points;
}

// The mode-n equilibrium at alpha, from the previous one's free-end slope when there is one.
shooting::Equilibrium shoot(const shooting::ShootingSolver& solver, double alpha, int mode,
                            const shooting::Equilibrium* previous) {
  if (previous != nullptr) {
    try {
      shooting::Equilibrium e = solver.refine(alpha, previous->tau_free * alpha / previous->alpha);
      if (e.mode == mode) return e;
    } catch (const ConvergenceError&) {
      // fall through to the bracketing solve
    }
  }
  return solver.solve(alpha, mode);
}

// The discrete equilibrium differs from its continuum seed by a correction (the mesh's interpolation error
// and the extensibility), which varies smoothly along the branch. Newton at EA/(mu g l) = 1e6 converges
// only from a start whose strains are nearly right, so each point starts from its own seed, whose strains
// are right by construction, plus the correction extrapolated from the previous points. The extrapolation
// variable is the continuum free-end radius rather than alpha: near the branch point the shape grows like
// sqrt(alpha - alpha_n), the correction is smooth in the amplitude but not in alpha.
class CorrectionPredictor {
 public:
  bool empty() const { return history_.empty(); }
  // The Lagrange extrapolation through the last kOrder + 1 points.
  Eigen::VectorXd predict(double y_free) const {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(history_.back().correction.size());
    for (std::size_t a = 0; a < history_.size(); ++a) {
      double weight = 1.0;
      for (std::size_t b = 0; b < history_.size(); ++b) {
        if (b != a) weight *= (y_free - history_[b].y_free) / (history_[a].y_free - history_[b].y_free);
      }
      c += weight * history_[a].correction;
    }
    return c;
  }
  // A point whose radius repeats an earlier one would make the extrapolation singular: it replaces it.
  void add(double y_free, Eigen::VectorXd correction) {
    std::erase_if(history_, [&](const Sample& s) { return std::abs(s.y_free - y_free) <= 1e-12 * std::abs(y_free); });
    if (history_.size() > kOrder) history_.erase(history_.begin());
    history_.push_back({y_free, std::move(correction)});
  }

 private:
  // Modes 1-5, 50 points each, total Newton iterations (linear / quadratic / cubic): to alpha = 50
  // 735 / 1228 / 1064, to alpha = 100 1986 / 1093 / 974. Cubic is the best to 100 and within 45% of the
  // best to 50; linear is twice as bad to 100.
  static constexpr std::size_t kOrder = 3;
  struct Sample {
    double y_free;
    Eigen::VectorXd correction;
  };
  std::vector<Sample> history_;
};

// The point from the predicted start, or from the bare seed when Newton fails from there, or last from the
// arc start.
template <DiscreteChainModel Model>
EquilibriumStability analyze_predicted(const Model& model, const shooting::Equilibrium& e,
                                       const AnalysisOptions& options, const Eigen::VectorXd& seed,
                                       const CorrectionPredictor& predictor) {
  if (!predictor.empty()) {
    try {
      return analyze_equilibrium(model, e, options, seed + predictor.predict(e.y_free));
    } catch (const ConvergenceError&) {
      // the seed alone, then the arc start
    }
  }
  return analyze_equilibrium(model, e, options);
}

template <DiscreteChainModel Model>
void sweep_branch(const Model& reference, BranchStability& branch, const SweepOptions& options,
                  const std::function<void(const std::string&)>& progress) {
  const shooting::ShootingSolver solver(options.analysis.shooting);
  shooting::Equilibrium previous;
  bool has_previous = false;
  CorrectionPredictor predictor;
  for (int i = 1; i <= options.points; ++i) {
    const double alpha = alpha_at(branch, options.alpha_max, i, options.points);
    const Model model = model_at(reference, alpha);
    if (progress) {
      std::ostringstream msg;
      msg << "stability: mode " << branch.mode << ", alpha " << alpha << " (" << i << "/" << options.points << ")";
      progress(msg.str());
    }
    try {
      if (branch.mode == 0) {
        branch.points.push_back(analyze_vertical(model, options.analysis));
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const shooting::Equilibrium e = shoot(solver, alpha, branch.mode, has_previous ? &previous : nullptr);
      branch.shooting_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Eigen::VectorXd seed = model.from_equilibrium(e);
      branch.points.push_back(analyze_predicted(model, e, options.analysis, seed, predictor));
      predictor.add(e.y_free, branch.points.back().q - seed);
      previous = e;
      has_previous = true;
    } catch (const DiscreteModeAbsent& absent) {
      branch.failures.push_back({alpha, absent.what(), SweepFailure::Kind::ModeAbsent});
    } catch (const ConvergenceError& failure) {
      branch.failures.push_back({alpha, failure.what(), SweepFailure::Kind::NotConverged});
    }
  }
}

}  // namespace

void SweepOptions::validate() const {
  if (modes.empty()) throw InputError("no modes selected: give at least one mode (0 = the vertical state)");
  for (int m : modes) {
    if (m < 0 || m > kMaxMode) {
      throw InputError("mode " + std::to_string(m) + " is out of range: use 0 to " + std::to_string(kMaxMode));
    }
  }
  if (!(alpha_max > 0.0) || !std::isfinite(alpha_max) || alpha_max > kMaxAlpha) {
    std::ostringstream msg;
    msg << "alpha max = " << alpha_max << " is out of range: use 0 < alpha max <= 1e4";
    throw InputError(msg.str());
  }
  if (points < 1 || points > 10000) {
    throw InputError("points = " + std::to_string(points) + " is out of range: use 1 to 10000");
  }
  analysis.validate();
}

template <int Dim>
std::vector<BranchStability> sweep_stability(const SweepOptions& options,
                                             const std::function<void(const std::string&)>& progress) {
  options.validate();
  return sweep_stability(make_model<Dim>(0.0, options.analysis), options, progress);
}

template <DiscreteChainModel Model>
std::vector<BranchStability> sweep_stability(const Model& model, const SweepOptions& options,
                                             const std::function<void(const std::string&)>& progress) {
  options.validate();
  const shooting::ContinuumReference continuum;
  std::vector<BranchStability> branches;
  for (int mode : options.modes) {
    BranchStability branch;
    branch.mode = mode;
    branch.alpha_start = mode == 0 ? 0.0 : continuum.critical_alpha(mode);
    if (mode == 0 || continuum.mode_exists(mode, options.alpha_max)) sweep_branch(model, branch, options, progress);
    branches.push_back(std::move(branch));
  }
  return branches;
}

template <int Dim>
EquilibriumStability analyze_mode(double alpha, int mode, const AnalysisOptions& options) {
  return analyze_mode(make_model<Dim>(alpha, options), alpha, mode, options);
}

namespace {

// Whether a point of the internal continuation is at alpha itself: its model's alpha is omega^2 with
// omega = sqrt(alpha), which may differ from alpha in the last bits.
bool at_same_alpha(double point_alpha, double alpha) { return std::abs(point_alpha - alpha) <= 1e-14 * alpha; }

// How the internal continuation of analyze_mode ended: a failure at alpha itself repeats the direct
// attempt's reason, which the message already gives.
std::string continuation_failure(const BranchStability& branch, double alpha) {
  if (branch.failures.empty()) return "no point converged.";
  const SweepFailure& last = branch.failures.back();
  if (at_same_alpha(last.alpha, alpha)) return "it failed at alpha itself as well, the same way.";
  return "it failed at alpha = " + format_number(last.alpha, 6) + ": " + last.reason;
}

// Whether analyze_mode solves a point that failed as `coarse` again on the mesh that follows its shape.
bool refinable(const MeshTooCoarse* coarse, const AnalysisOptions& options) {
  return coarse != nullptr && options.refine_mesh_for_shape && coarse->elements_needed() <= kMaxElements;
}

// The same discretization and chain on another number of elements (beads for the lumped chain).
template <int Dim>
CableModel<Dim> with_elements(const CableModel<Dim>& model, int elements) {
  return CableModel<Dim>(model.chain(), elements, model.discretization());
}
template <int Dim>
lumped::LumpedChainModel<Dim> with_elements(const lumped::LumpedChainModel<Dim>& model, int beads) {
  return lumped::LumpedChainModel<Dim>(model.chain(), beads);
}

// analyze_mode on reference's own mesh; a MeshTooCoarse that may be refined is thrown at once.
template <DiscreteChainModel Model>
EquilibriumStability analyze_on_mesh(const Model& reference, double alpha, int mode, const AnalysisOptions& options) {
  const Model model = model_at(reference, alpha);
  if (mode == 0) return analyze_vertical(model, options);
  const shooting::Equilibrium e = shooting::ShootingSolver(options.shooting).solve(alpha, mode);
  try {
    return analyze_equilibrium(model, e, options);
  } catch (const DiscreteModeAbsent&) {
    throw;
  } catch (const ConvergenceError& direct) {
    const auto* coarse = dynamic_cast<const MeshTooCoarse*>(&direct);
    if (refinable(coarse, options)) throw;
    SweepOptions along;
    along.modes = {mode};
    along.alpha_max = alpha;
    along.points = kContinuationPoints;
    along.analysis = options;
    const BranchStability branch = sweep_stability(reference, along).front();
    if (!branch.points.empty() && at_same_alpha(branch.points.back().alpha, alpha)) {
      return branch.points.back();
    }
    const std::string what = std::string(direct.what()) + " Continued along the branch from alpha_" +
                             std::to_string(mode) + " in " + std::to_string(kContinuationPoints) + " steps, " +
                             continuation_failure(branch, alpha);
    // A mesh too coarse for the shape stays one: the caller may refine it.
    if (coarse != nullptr) throw MeshTooCoarse(what, coarse->elements_needed());
    throw ConvergenceError(what);
  }
}

}  // namespace

template <DiscreteChainModel Model>
EquilibriumStability analyze_mode(const Model& reference, double alpha, int mode, const AnalysisOptions& options) {
  try {
    return analyze_on_mesh(reference, alpha, mode, options);
  } catch (const MeshTooCoarse& coarse) {
    if (!refinable(&coarse, options)) throw;
    AnalysisOptions refined = options;
    refined.elements = coarse.elements_needed();
    EquilibriumStability r = analyze_on_mesh(with_elements(reference, refined.elements), alpha, mode, refined);
    r.refined_from = reference.elements();
    r.warnings.push_back("the statics did not converge on " + std::to_string(r.refined_from) + " elements of the " +
                         Model::kName + ", too few for the shape: solved on " + std::to_string(r.elements) +
                         " (at most " + format_number(kMaxTurnPerElement, 2) + " rad per element)");
    return r;
  }
}

template std::vector<BranchStability> sweep_stability<2>(const SweepOptions&,
                                                        const std::function<void(const std::string&)>&);
template std::vector<BranchStability> sweep_stability<3>(const SweepOptions&,
                                                        const std::function<void(const std::string&)>&);
template EquilibriumStability analyze_mode<2>(double, int, const AnalysisOptions&);
template EquilibriumStability analyze_mode<3>(double, int, const AnalysisOptions&);

// Every discretization's (the ANCF cable's and the lumped chain's, a second one for cross-checks).
#define HELICOSEIR_SWEEPS(MODEL)                                                                                  \
  template std::vector<BranchStability> sweep_stability(const MODEL&, const SweepOptions&,                      \
                                                        const std::function<void(const std::string&)>&);       \
  template EquilibriumStability analyze_mode(const MODEL&, double, int, const AnalysisOptions&);
HELICOSEIR_SWEEPS(CableModel<2>)
HELICOSEIR_SWEEPS(CableModel<3>)
HELICOSEIR_SWEEPS(lumped::LumpedChainModel<2>)
HELICOSEIR_SWEEPS(lumped::LumpedChainModel<3>)
#undef HELICOSEIR_SWEEPS

}  // namespace helicoseir::ancf
