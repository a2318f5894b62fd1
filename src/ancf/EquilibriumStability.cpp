#include "ancf/EquilibriumStability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "lumped/LumpedChainModel.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::ancf {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Linear interpolation of the continuum tension at arc length s (per l).
double continuum_tension(const std::vector<shooting::ShapeSample>& shape, double s) {
  auto upper = std::lower_bound(shape.begin(), shape.end(), s,
                                [](const shooting::ShapeSample& a, double v) { return a.s < v; });
  if (upper == shape.begin()) ++upper;
  if (upper == shape.end()) --upper;
  const auto& a = *(upper - 1);
  const auto& b = *upper;
  const double xi = (s - a.s) / (b.s - a.s);
  return (1.0 - xi) * a.tension + xi * b.tension;
}

template <DiscreteChainModel Model>
int nodal_sign_changes(const Model& model, const Eigen::VectorXd& q) {
  // A node within round-off of the axis counts as no sign (the top always is).
  int changes = 0;
  double previous = 0.0;
  for (const auto& node : model.node_positions(q)) {
    const double y = node[1];
    if (std::abs(y) < 1e-12) continue;
    if (previous != 0.0 && (y > 0.0) != (previous > 0.0)) ++changes;
    previous = y;
  }
  return changes;
}

// e with samples close enough for the mesh: the plain start interpolates between them, and so does the
// continuum tension the discrete one is checked against. Where the shape turns by more than
// kMaxTurnPerElement between two samples (the corners of high modes at high alpha, across which the tension
// drops up to a hundredfold within 2 / kappa) they are too far apart for a mesh that follows the shape, and e
// is described again with four samples per element (when that is more than it has).
shooting::Equilibrium resolved_for_mesh(const shooting::Equilibrium& e, int elements,
                                        const shooting::ShootingOptions& shooting) {
  const auto sharp = [](const shooting::ShapeSample& a, const shooting::ShapeSample& b) {
    return std::abs(b.phi - a.phi) > kMaxTurnPerElement;
  };
  const int samples = 4 * elements + 1;
  if (samples <= static_cast<int>(e.shape.size()) ||
      std::adjacent_find(e.shape.begin(), e.shape.end(), sharp) == e.shape.end()) {
    return e;
  }
  return shooting::ShootingSolver(shooting).describe(e.tau_free, e.alpha, samples);
}

template <DiscreteChainModel Model>
void check_tensions(const Model& model, const Eigen::VectorXd& q,
                    const std::vector<shooting::ShapeSample>& shape, const AnalysisOptions& options,
                    EquilibriumStability& out) {
  const std::vector<double> tensions = model.quadrature_tensions(q);
  const std::vector<double> s = model.quadrature_arc_lengths();
  double max_continuum = 0.0;
  for (const auto& sample : shape) max_continuum = std::max(max_continuum, sample.tension);
  out.min_tension = *std::min_element(tensions.begin(), tensions.end());
  double max_error = 0.0;
  for (std::size_t g = 0; g < tensions.size(); ++g) {
    max_error = std::max(max_error, std::abs(tensions[g] - continuum_tension(shape, s[g])));
  }
  out.max_tension_error = max_error / max_continuum;
  // With bending stiffness the flexible continuum's tension is no reference (shear carries part of the
  // load): only spurious compression remains a sign of locking.
  const bool deviates = options.bending_stiffness > 0.0
                            ? out.min_tension < -options.tension_tolerance * max_continuum
                            : out.max_tension_error > options.tension_tolerance;
  out.locking_suspected = deviates;
  if (deviates) {
    out.warnings.push_back("locking suspected: quadrature-point tensions differ from the continuum tension by up to " +
                           format_number(out.max_tension_error, 4) + " of its maximum (min tension " +
                           format_number(out.min_tension, 4) +
                           "); use more elements or the default projected axial strain");
  }
}

// (A wrong node count of a mode never gets here: check_on_branch refuses it.)
void check_modal(EquilibriumStability& out) {
  out.count_mismatch = !out.modal.counts_agree();
  if (out.count_mismatch) {
    out.warnings.push_back("the eigen-solver finds " + std::to_string(out.modal.unstable_count) +
                           " negative eigenvalues, the LDL^T inertia " +
                           std::to_string(out.modal.inertia_unstable));
  }
}

// A discrete equilibrium of mode n has n - 1 sign changes of y at the nodes and an amplitude near the one
// expected on the discrete branch; Newton started near a branch point can instead fall onto the vertical
// state (or another branch), whose count must never be reported for the mode.
void check_on_branch(const EquilibriumStability& out, double expected_y_free, const char* model_name) {
  const bool right_nodes = out.interior_sign_changes == out.mode - 1;
  const bool right_amplitude = std::abs(out.y_free) >= 0.25 * std::abs(expected_y_free);
  if (right_nodes && right_amplitude) return;
  std::ostringstream msg;
  msg.precision(4);
  msg << "the statics of the " << model_name << " at alpha = " << out.alpha << " left the mode-" << out.mode << " branch: ";
  if (!right_amplitude) {
    msg << "free-end radius " << out.y_free << " where about " << expected_y_free
        << " is expected on the discrete branch (it fell onto the vertical state)";
  } else {
    msg << "the discrete shape has " << out.interior_sign_changes << " sign changes of y, mode " << out.mode
        << " has " << out.mode - 1;
  }
  throw ConvergenceError(msg.str());
}

template <DiscreteChainModel Model>
EquilibriumStability analyze(const Model& model, const Eigen::VectorXd& start,
                             const std::vector<shooting::ShapeSample>& shape, int mode, double y_free_shooting,
                             const AnalysisOptions& options, double expected_y_free) {
  EquilibriumStability out;
  out.alpha = model.chain().alpha();
  out.mode = mode;
  out.elements = model.elements();
  out.y_free_shooting = y_free_shooting;

  const auto statics_start = Clock::now();
  const StaticSolution statics = solve_static(model, start, options.statics);
  out.statics_seconds = seconds_since(statics_start);
  out.q = statics.q;
  out.newton_iterations = statics.iterations;
  out.ea_stages = statics.ea_stages;
  const auto end = model.free_end_position(out.q);
  out.x_free = end[0];
  out.y_free = end[1];
  out.interior_sign_changes = nodal_sign_changes(model, out.q);
  if (mode > 0) check_on_branch(out, expected_y_free, Model::kName);

  const auto eigen_start = Clock::now();
  const double omega2 = model.chain().omega * model.chain().omega;
  out.modal = modal_analysis(model.tangent_stiffness(out.q), model.mass(), -omega2 - 1.0, options.stability);
  out.eigen_seconds = seconds_since(eigen_start);

  check_tensions(model, out.q, shape, options, out);
  check_modal(out);
  return out;
}

}  // namespace

void AnalysisOptions::validate() const {
  if (elements < 1 || elements > kMaxElements) {
    throw InputError("elements = " + std::to_string(elements) + " is out of range: use 1 to " +
                     std::to_string(kMaxElements));
  }
  chain::ChainProperties p;
  p.axial_stiffness = axial_stiffness;
  p.bending_stiffness = bending_stiffness;
  p.validate();
  discretization.validate();
}

namespace {
// In the dimensionless units (l = g = 1), alpha = omega^2.
double omega_at(double alpha) {
  if (!(alpha >= 0.0) || !std::isfinite(alpha)) {
    throw InputError("alpha = " + std::to_string(alpha) + " is out of range: it must be a finite number >= 0");
  }
  return std::sqrt(alpha);
}
}  // namespace

template <int Dim>
CableModel<Dim> make_model(double alpha, const AnalysisOptions& options) {
  options.validate();
  chain::ChainProperties p;
  p.axial_stiffness = options.axial_stiffness;
  p.bending_stiffness = options.bending_stiffness;
  p.omega = omega_at(alpha);
  return CableModel<Dim>(p, options.elements, options.discretization);
}

template <DiscreteChainModel Model>
Model model_at(const Model& model, double alpha) { return model.with_omega(omega_at(alpha)); }

template <int Dim>
EquilibriumStability analyze_equilibrium(const shooting::Equilibrium& e, const AnalysisOptions& options) {
  return analyze_equilibrium(make_model<Dim>(e.alpha, options), e, options);
}

namespace {

// Within this relative distance of alpha_n the discrete branch point (shifted by the mesh and by the
// extensibility) is computed: farther out the shift changes the amplitude by far less than the mesh does.
constexpr double kOnsetDistance = 1e-2;

// The discrete mode-n branch starts at alpha_n^h, not at alpha_n: its amplitude near onset is about
// y_free sqrt((alpha - alpha_n^h) / (alpha - alpha_n)). Throws DiscreteModeAbsent when alpha <= alpha_n^h.
struct DiscreteOnset {
  bool near = false;         // within kOnsetDistance of alpha_n
  double branch_point = 0.0;  // alpha_n^h when near
  double amplitude_ratio = 1.0;
};

template <DiscreteChainModel Model>
DiscreteOnset discrete_onset(const Model& model, const shooting::Equilibrium& e,
                             const AnalysisOptions& options) {
  const double critical = shooting::ContinuumReference(model.chain()).critical_alpha(e.mode);
  if (e.alpha / critical - 1.0 >= kOnsetDistance) return {};
  const double discrete = discrete_branch_point(model, e.mode, options);
  if (!(e.alpha > discrete)) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "mode " << e.mode << " does not exist on this cable at alpha = " << e.alpha << ": its discrete branch"
        << " point is alpha_" << e.mode << "^h = " << discrete << " (the continuum alpha_" << e.mode << " = "
        << critical << ", shifted by the mesh and the extensibility EA); choose alpha above alpha_" << e.mode
        << "^h, or more elements and a higher EA to move it toward alpha_" << e.mode;
    throw DiscreteModeAbsent(msg.str());
  }
  return {true, discrete, std::sqrt((e.alpha - discrete) / (e.alpha - critical))};
}

// The amplitude-constrained statics at free-end radius y from q. Farther from the branch point the bordered
// Newton can diverge from the rescaled seed (mode 5 at alpha 55.9039 on 64 elements, 3e-3 above alpha_5,
// jumped to alpha 5.8) while it converges at a fifth of the amplitude: the branch is regular in y, so the
// target is then reached by continuation in y from the largest fraction f = 2^-k (k <= 6) that converges.
// Each attempt at a fraction f starts at the alpha the onset law alpha = a + k y^2 gives it (through the
// branch point `discrete` and the target), from the last point rescaled radially; the step in f doubles
// after a success and halves after a failure (down to 1e-3). Returns the last attempt's outcome.
template <DiscreteChainModel Model>
AmplitudeSolution continue_in_amplitude(const Model& model, const Eigen::VectorXd& q, double y, double discrete,
                                        const StaticOptions& statics) {
  const double alpha = model.chain().alpha();
  const auto attempt = [&](const Eigen::VectorXd& from, double from_fraction, double fraction) {
    return solve_static_at_amplitude(model_at(model, discrete + (alpha - discrete) * fraction * fraction),
                                     model.radially_scaled(from, fraction / from_fraction), fraction * y, statics);
  };
  AmplitudeSolution last = solve_static_at_amplitude(model, q, y, statics);
  double reached = 1.0;
  for (int halvings = 0; !last.converged() && halvings < 6; ++halvings) {
    reached *= 0.5;
    last = attempt(q, 1.0, reached);
  }
  if (!last.converged()) return last;
  double step = reached;
  while (reached < 1.0) {
    const double next = std::min(1.0, reached + step);
    AmplitudeSolution trial = attempt(last.q, reached, next);
    if (trial.converged()) {
      last = std::move(trial);
      reached = next;
      step *= 2.0;
    } else if ((step *= 0.5) < 1e-3) {
      return trial;
    }
  }
  return last;
}

// The largest curvature of e's tangent (per l), from the shape described finely (see elements_to_follow).
double max_curvature(const shooting::Equilibrium& e, const shooting::ShootingOptions& shooting) {
  constexpr int kSamples = 100001;
  const shooting::Equilibrium fine = shooting::ShootingSolver(shooting).describe(e.tau_free, e.alpha, kSamples);
  double rate = 0.0;
  for (std::size_t i = 1; i < fine.shape.size(); ++i) {
    rate = std::max(rate, std::abs(fine.shape[i].phi - fine.shape[i - 1].phi) / (fine.shape[i].s - fine.shape[i - 1].s));
  }
  return rate;
}

int elements_for(double curvature) {
  return static_cast<int>(std::ceil(std::min(curvature / kMaxTurnPerElement, 1e9)));
}

// The statics of e failed on `elements`: the advice is the one the user can follow. A mesh too coarse for
// the shape is a MeshTooCoarse naming the mesh that follows it; on a mesh that follows it no option helps.
[[noreturn]] void throw_statics_failure(const std::string& what, const shooting::Equilibrium& e, int elements,
                                        const shooting::ShootingOptions& shooting) {
  const double curvature = max_curvature(e, shooting);
  const int needed = elements_for(curvature);
  const std::string turn = format_number(curvature / elements, 2);
  if (needed <= elements) {
    throw ConvergenceError(what + " The mesh follows the shape (at most " + turn +
                           " rad per element); this point is beyond what the statics solver reaches.");
  }
  const std::string advice = " The shape's tangent turns at up to " + format_number(curvature, 4) +
                             " rad per unit length, " + turn + " rad per element length on " +
                             std::to_string(elements) + " elements; at most " + format_number(kMaxTurnPerElement, 2) +
                             " rad per element the statics converged at every point measured (to alpha = 1e4): " +
                             (needed <= kMaxElements ? "use --elements " + std::to_string(needed) + " or more."
                                                     : "that takes " + std::to_string(needed) + " elements, more than the " +
                                                           std::to_string(kMaxElements) + " allowed.");
  throw MeshTooCoarse(what + advice, needed);
}

// Near alpha_n^h, Newton at fixed alpha falls onto the vertical state from any start off the discrete
// branch. The branch is regular in its amplitude, so the start is found there: the statics with y_free
// fixed give the alpha of that amplitude, and the amplitude is corrected by the onset law
// alpha = a + k y_free^2 until that alpha is the requested one. a is alpha_n^h at first; once two points
// are known, a and k come from them (alpha_n^h itself is only as accurate as the statics' round-off floor).
template <DiscreteChainModel Model>
Eigen::VectorXd onset_start(const Model& model, const shooting::Equilibrium& e,
                            const AnalysisOptions& options, double discrete, double expected_y_free) {
  const double alpha = model.chain().alpha();
  Eigen::VectorXd q = model.radially_scaled(model.from_equilibrium(e), expected_y_free / e.y_free);
  double y = expected_y_free;
  double previous_y2 = 0.0, previous_alpha = discrete;
  for (int correction = 0; correction < 12; ++correction) {
    const AmplitudeSolution branch = continue_in_amplitude(model, q, y, discrete, options.statics);
    if (!branch.converged()) break;
    q = branch.q;
    if (std::abs(branch.alpha - alpha) <= 1e-12 * alpha) return q;
    const double y2 = y * y;
    const double slope = (branch.alpha - previous_alpha) / (y2 - previous_y2);
    const double next_y2 = y2 + (alpha - branch.alpha) / slope;
    if (!(slope > 0.0) || !(next_y2 > 0.0)) break;
    previous_y2 = y2;
    previous_alpha = branch.alpha;
    const double ratio = std::sqrt(next_y2 / y2);
    q = model.radially_scaled(q, ratio);
    y *= ratio;
  }
  std::ostringstream msg;
  msg.precision(6);
  msg << "the statics of the " << Model::kName << " found no point of the discrete mode-" << e.mode << " branch at alpha = " << alpha
      << " (its branch point alpha^h = " << discrete << "): the amplitude-constrained Newton did not converge.";
  throw_statics_failure(msg.str(), e, model.elements(), options.shooting);
}

}  // namespace

int elements_to_follow(const shooting::Equilibrium& e, const shooting::ShootingOptions& shooting) {
  return std::max(1, elements_for(max_curvature(e, shooting)));
}

template <DiscreteChainModel Model>
double discrete_branch_point(const Model& model, int mode, const AnalysisOptions& options) {
  AnalysisOptions enough = options;
  enough.stability.eigenvalues = std::max(options.stability.eigenvalues, mode + 1);
  // On the vertical state the lateral eigenvalues are alpha_k^h - alpha exactly: the centrifugal term is
  // -alpha M on the radial coordinates and nothing else depends on alpha there.
  const EquilibriumStability vertical = analyze_vertical(model, enough);
  return model.chain().alpha() + vertical.modal.eigenvalues.at(mode - 1);
}

namespace {

void warn_if_onset_shifted(EquilibriumStability& out, double discrete_branch_point, const char* model_name) {
  if (std::abs(out.y_free - out.y_free_shooting) <= 1e-3 * std::abs(out.y_free_shooting)) return;
  out.warnings.push_back("near the branch point: the discrete branch starts at alpha^h = " +
                         format_number(discrete_branch_point, 12) + " (mesh and extensibility), so the " + model_name +
                         "'s free-end radius differs from the continuum's by " +
                         format_number(out.y_free / out.y_free_shooting - 1.0, 3) + " (relative)");
}

template <DiscreteChainModel Model>
Model with_bending(const Model& model, double ei) {
  chain::ChainProperties p = model.chain();
  p.bending_stiffness = ei;
  return model.with_chain(p);
}

// One stage of the continuation in EI: the equilibrium of `stiffer` from q, if the statics converge and stay
// on the mode's branch.
template <DiscreteChainModel Model>
std::optional<Eigen::VectorXd> bending_stage(const Model& stiffer, const Eigen::VectorXd& q, int mode,
                                             const AnalysisOptions& options) {
  try {
    Eigen::VectorXd next = solve_static(stiffer, q, options.statics).q;
    if (nodal_sign_changes(stiffer, next) != mode - 1) return std::nullopt;
    return next;
  } catch (const ConvergenceError&) {
    return std::nullopt;  // solve_static reports failure by exception: the stage is retried smaller
  }
}

// The continuum seed has no bending stiffness, and a stiff cable's equilibrium lies far from it. Starting
// from the EI = 0 discrete equilibrium, EI is raised tenfold per stage from 1e-4 of the target (a failed
// stage is retried with the square root of its factor), each stage from the last one, until the target
// EI. Throws DiscreteModeAbsent naming the largest EI reached: bending stiffness raises the branch points,
// so past some EI the mode may not exist at this alpha at all.
template <DiscreteChainModel Model>
Eigen::VectorXd continue_in_bending(const Model& model, const shooting::Equilibrium& e,
                                    const AnalysisOptions& options) {
  AnalysisOptions flexible = options;
  flexible.bending_stiffness = 0.0;
  const double target = options.bending_stiffness;
  Eigen::VectorXd q = analyze_equilibrium(with_bending(model, 0.0), e, flexible).q;
  double reached = 0.0, factor = 10.0;
  double ei = 1e-4 * target;
  while (reached < target) {
    if (std::optional<Eigen::VectorXd> next = bending_stage(with_bending(model, ei), q, e.mode, options)) {
      q = std::move(*next);
      reached = ei;
      ei = std::min(target, ei * factor);
      continue;
    }
    factor = std::sqrt(factor);
    if (factor < 1.05) {
      std::ostringstream msg;
      msg.precision(4);
      msg << "the mode-" << e.mode << " equilibrium at alpha = " << e.alpha << " was followed from EI = 0 to EI = "
          << reached << " (mu g l^3) but not to EI = " << ei << " and beyond: bending stiffness raises the"
          << " branch points, so at EI = " << target << " the mode may not exist at this alpha (try a smaller"
          << " --ei or a larger alpha)";
      throw DiscreteModeAbsent(msg.str());
    }
    ei = std::min(target, (reached > 0.0 ? reached : 1e-4 * target / 10.0) * factor);
  }
  return q;
}

}  // namespace

template <DiscreteChainModel Model>
EquilibriumStability analyze_equilibrium(const Model& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options) {
  const DiscreteOnset onset = discrete_onset(model, e, options);
  const double expected = onset.amplitude_ratio * e.y_free;
  const shooting::Equilibrium resolved = resolved_for_mesh(e, model.elements(), options.shooting);
  const std::vector<shooting::ShapeSample>& reference = resolved.shape;
  if (onset.near) {
    EquilibriumStability out = analyze(model, onset_start(model, e, options, onset.branch_point, expected), reference,
                                       e.mode, e.y_free, options, expected);
    warn_if_onset_shifted(out, onset.branch_point, Model::kName);
    return out;
  }
  try {
    return analyze(model, model.from_equilibrium(resolved), reference, e.mode, e.y_free, options, expected);
  } catch (const ConvergenceError& plain) {
    // The arc start: eight samples per element put one on every node, so the nodal data are the
    // continuum's own, and the slopes are kept on each element's arc (see CableModel::from_equilibrium).
    const shooting::Equilibrium fine =
        shooting::ShootingSolver(options.shooting).describe(e.tau_free, e.alpha, 8 * model.elements() + 1);
    try {
      return analyze(model, model.from_equilibrium(fine, true, Model::Slopes::Arc), reference, e.mode,
                     e.y_free, options, expected);
    } catch (const ConvergenceError& arc) {
      if (options.bending_stiffness > 0.0) {
        return analyze(model, continue_in_bending(model, e, options), reference, e.mode, e.y_free, options, 0.0);
      }
      throw_statics_failure(std::string(plain.what()) + " From the arc start (slopes kept on each element's arc): " +
                                arc.what(), e, model.elements(), options.shooting);
    }
  }
}

template <DiscreteChainModel Model>
EquilibriumStability analyze_equilibrium(const Model& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options, const Eigen::VectorXd& start) {
  const double expected = discrete_onset(model, e, options).amplitude_ratio * e.y_free;
  return analyze(model, start, resolved_for_mesh(e, model.elements(), options.shooting).shape, e.mode, e.y_free,
                 options, expected);
}

template <int Dim>
EquilibriumStability analyze_vertical(double alpha, const AnalysisOptions& options) {
  return analyze_vertical(make_model<Dim>(alpha, options), options);
}

template <DiscreteChainModel Model>
EquilibriumStability analyze_vertical(const Model& model, const AnalysisOptions& options) {
  const shooting::Equilibrium vertical = shooting::ContinuumReference(model.chain()).vertical_state(model.chain().alpha());
  return analyze(model, model.vertical_state(), vertical.shape, 0, 0.0, options, 0.0);
}

// The entry points for the plane and for space, and the analyses on each model (the ANCF cable and the
// lumped chain, a second discretization for cross-checks).
#define HELICOSEIR_ANALYSES(DIM)                                                                                   \
  template CableModel<DIM> make_model<DIM>(double, const AnalysisOptions&);                                         \
  template EquilibriumStability analyze_equilibrium<DIM>(const shooting::Equilibrium&, const AnalysisOptions&);     \
  template EquilibriumStability analyze_vertical<DIM>(double, const AnalysisOptions&);
#define HELICOSEIR_MODEL_ANALYSES(MODEL)                                                                           \
  template MODEL model_at(const MODEL&, double);                                                                    \
  template EquilibriumStability analyze_equilibrium(const MODEL&, const shooting::Equilibrium&,                     \
                                                    const AnalysisOptions&);                                        \
  template EquilibriumStability analyze_equilibrium(const MODEL&, const shooting::Equilibrium&,                     \
                                                    const AnalysisOptions&, const Eigen::VectorXd&);                \
  template double discrete_branch_point(const MODEL&, int, const AnalysisOptions&);                                 \
  template EquilibriumStability analyze_vertical(const MODEL&, const AnalysisOptions&);
HELICOSEIR_ANALYSES(2)
HELICOSEIR_ANALYSES(3)
HELICOSEIR_MODEL_ANALYSES(CableModel<2>)
HELICOSEIR_MODEL_ANALYSES(CableModel<3>)
HELICOSEIR_MODEL_ANALYSES(lumped::LumpedChainModel<2>)
HELICOSEIR_MODEL_ANALYSES(lumped::LumpedChainModel<3>)
#undef HELICOSEIR_MODEL_ANALYSES
#undef HELICOSEIR_ANALYSES

}  // namespace helicoseir::ancf
