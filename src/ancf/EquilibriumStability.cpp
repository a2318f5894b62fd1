#include "ancf/EquilibriumStability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "linear/BesselLinearization.hpp"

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

int nodal_sign_changes(const CableModel<2>& model, const Eigen::VectorXd& q) {
  // y of node i (i >= 1) is free coordinate 4 i - 1; a node within round-off of the axis counts as no sign.
  int changes = 0;
  double previous = 0.0;
  for (int node = 1; node <= model.elements(); ++node) {
    const double y = q[4 * node - 1];
    if (std::abs(y) < 1e-12) continue;
    if (previous != 0.0 && (y > 0.0) != (previous > 0.0)) ++changes;
    previous = y;
  }
  return changes;
}

void check_tensions(const CableModel<2>& model, const Eigen::VectorXd& q,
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
  if (out.max_tension_error > options.tension_tolerance) {
    out.warnings.push_back("locking suspected: quadrature-point tensions differ from the continuum tension by up to " +
                           format_number(out.max_tension_error, 4) + " of its maximum (min tension " +
                           format_number(out.min_tension, 4) +
                           "); use more elements or the default projected axial strain");
  }
}

void check_modal(EquilibriumStability& out) {
  if (!out.modal.counts_agree()) {
    out.warnings.push_back("the eigen-solver finds " + std::to_string(out.modal.unstable_count) +
                           " negative eigenvalues, the LDL^T inertia " +
                           std::to_string(out.modal.inertia_unstable));
  }
  if (out.mode > 0 && out.interior_sign_changes != out.mode - 1) {
    out.warnings.push_back("the discrete equilibrium has " + std::to_string(out.interior_sign_changes) +
                           " sign changes of y, mode " + std::to_string(out.mode) + " has " +
                           std::to_string(out.mode - 1));
  }
}

EquilibriumStability analyze(const CableModel<2>& model, const Eigen::VectorXd& start,
                             const std::vector<shooting::ShapeSample>& shape, int mode, double y_free_shooting,
                             const AnalysisOptions& options) {
  EquilibriumStability out;
  out.alpha = model.parameters().alpha();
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

  const auto eigen_start = Clock::now();
  const double omega2 = model.parameters().omega * model.parameters().omega;
  out.modal = modal_analysis(model.tangent_stiffness(out.q), model.mass(), -omega2 - 1.0, options.stability);
  out.eigen_seconds = seconds_since(eigen_start);

  check_tensions(model, out.q, shape, options, out);
  check_modal(out);
  return out;
}

}  // namespace

void AnalysisOptions::validate() const {
  if (elements < 1 || elements > 100000) {
    throw InputError("elements = " + std::to_string(elements) + " is out of range: use 1 to 100000");
  }
  CableParameters p;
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

CableModel<2> make_model(double alpha, const AnalysisOptions& options) {
  options.validate();
  CableParameters p;
  p.axial_stiffness = options.axial_stiffness;
  p.bending_stiffness = options.bending_stiffness;
  p.omega = omega_at(alpha);
  return CableModel<2>(p, options.elements, options.discretization);
}

CableModel<2> model_at(const CableModel<2>& model, double alpha) { return model.with_omega(omega_at(alpha)); }

EquilibriumStability analyze_equilibrium(const shooting::Equilibrium& e, const AnalysisOptions& options) {
  return analyze_equilibrium(make_model(e.alpha, options), e, options);
}

EquilibriumStability analyze_equilibrium(const CableModel<2>& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options) {
  try {
    return analyze(model, model.from_equilibrium(e), e.shape, e.mode, e.y_free, options);
  } catch (const ConvergenceError& plain) {
    // The arc start: eight samples per element put one on every node, so the nodal data are the
    // continuum's own, and the slopes are kept on each element's arc (see CableModel::from_equilibrium).
    const shooting::Equilibrium fine =
        shooting::ShootingSolver().describe(e.tau_free, e.alpha, 8 * model.elements() + 1);
    try {
      return analyze(model, model.from_equilibrium(fine, true, CableModel<2>::Slopes::Arc), e.shape, e.mode,
                     e.y_free, options);
    } catch (const ConvergenceError& arc) {
      throw ConvergenceError(std::string(plain.what()) + " From the arc start (slopes kept on each element's arc): " +
                             arc.what());
    }
  }
}

EquilibriumStability analyze_equilibrium(const CableModel<2>& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options, const Eigen::VectorXd& start) {
  return analyze(model, start, e.shape, e.mode, e.y_free, options);
}

EquilibriumStability analyze_vertical(double alpha, const AnalysisOptions& options) {
  return analyze_vertical(make_model(alpha, options), options);
}

EquilibriumStability analyze_vertical(const CableModel<2>& model, const AnalysisOptions& options) {
  const std::vector<shooting::ShapeSample> shape = {{0.0, 0.0, 0.0, 0.0, 1.0}, {1.0, 1.0, 0.0, 0.0, 0.0}};
  return analyze(model, model.vertical_state(), shape, 0, 0.0, options);
}

std::vector<double> vertical_eigenvalues(double alpha, int count) {
  std::vector<double> lambda;
  for (int k = 1; k <= count; ++k) lambda.push_back(linear::critical_alpha(k) - alpha);
  return lambda;
}

}  // namespace helicoseir::ancf
