#pragma once
// The pipeline of issue 4 for one point of a branch: the shooting equilibrium seeds the ANCF cable, Newton
// finds the discrete equilibrium, the lowest eigenvalues of K v = lambda M v give its stability. Everything
// is dimensionless (l = mu = g = 1, omega = sqrt(alpha)): eigenvalues in g/l, tensions in mu g l.
//
// The discrete equilibrium is checked against the continuum: the tension at every axial quadrature point is
// compared with the shooting tension at the same arc length. Locking shows up as spurious compression
// inside curved elements and as a wrong number of unstable directions; it is flagged in `warnings`.
#include <string>
#include <vector>

#include "ancf/CableModel.hpp"
#include "ancf/DiscreteModel.hpp"
#include "ancf/ModalStability.hpp"
#include "ancf/StaticSolver.hpp"
#include "common/Errors.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::ancf {

// The discrete mode does not exist at this alpha: below the discrete branch point, or at a bending stiffness
// that has moved the branch point above alpha. No start or continuation along the branch can help.
class DiscreteModeAbsent : public ConvergenceError {
 public:
  using ConvergenceError::ConvergenceError;
};

// The statics failed on a mesh too coarse for the shape: the continuum's tangent turns by more than
// kMaxTurnPerElement within one element. elements_needed() is the mesh that follows it (elements_to_follow).
class MeshTooCoarse : public ConvergenceError {
 public:
  MeshTooCoarse(const std::string& what, int elements_needed)
      : ConvergenceError(what), elements_needed_(elements_needed) {}
  int elements_needed() const { return elements_needed_; }

 private:
  int elements_needed_;
};

// Newton from the continuum's start reaches the discrete equilibrium once its tangent turns by at most this
// within one element (rad). Measured from the arc start at alpha 1e3 to 1e4 (modes 5, 8, 10, 15, whose
// corners turn by nearly pi within 2 / kappa, kappa up to alpha / 2): converged at 0.076 to 0.18, failed at
// 0.15 (mode 8 at 1e4) and at every turn of 0.23 or more; a 100-point sweep on 256 elements fails for
// mode 10 beyond alpha 430 (0.85 rad), so no continuation in alpha replaces the mesh.
inline constexpr double kMaxTurnPerElement = 0.1;

inline shooting::ShootingOptions seed_shooting_options() {
  shooting::ShootingOptions o;
  o.accuracy = 1e-8;
  return o;
}

struct AnalysisOptions {
  int elements = 64;
  double axial_stiffness = 1e6;     // EA / (mu g l)
  double bending_stiffness = 0.0;   // EI / (mu g l^3)
  Discretization discretization;
  StaticOptions statics;
  StabilityOptions stability;
  double tension_tolerance = 0.05;  // flag |T_h - T| > this * max T (locking or a wrong state)
  // Whether analyze_mode may solve a point again on the mesh that follows its shape (elements_to_follow, at
  // most kMaxElements) where the statics fail on `elements` as too coarse for it (MeshTooCoarse). Off: a
  // count the user chose is kept and the failure names the one to give; the command line and the Python
  // module turn it on for a single point when no element count was given.
  bool refine_mesh_for_shape = false;
  // The continuum seed. Its amplitude is needed to far less than the mesh's own error (1e-4 on 64 elements),
  // so it may come closer to alpha_n than a `solve` (1e-10) before the rounding of alpha limits it.
  shooting::ShootingOptions shooting = seed_shooting_options();

  void validate() const;  // InputError for element counts or stiffnesses out of range
};

struct EquilibriumStability {
  double alpha = 0.0;
  int mode = 0;                      // 0: the vertical state
  int elements = 0;
  int refined_from = 0;              // the mesh too coarse for the shape that `elements` replaced (0: none)
  Eigen::VectorXd q;                 // discrete equilibrium
  double y_free = 0.0;               // ANCF free-end radius / l
  double x_free = 0.0;               // ANCF free-end depth / l
  double y_free_shooting = 0.0;      // continuum value
  double min_tension = 0.0;          // lowest quadrature-point tension / (mu g l)
  double max_tension_error = 0.0;    // max |T_h - T| / max T over the quadrature points
  int interior_sign_changes = 0;     // of y at the nodes (top excluded): mode - 1 if the shape is right
  ModalResult modal;
  bool locking_suspected = false;    // quadrature-point tensions off the continuum's (see tension_tolerance)
  bool count_mismatch = false;       // Spectra's negative eigenvalues differ from the LDL^T inertia
  int newton_iterations = 0;
  int ea_stages = 0;
  double statics_seconds = 0.0;      // Newton (without the shooting solve)
  double eigen_seconds = 0.0;        // LDL^T inertia and Spectra
  std::vector<std::string> warnings;
};

// The analyses take any DiscreteChainModel (they are instantiated for CableModel<2> and CableModel<3>); the
// overloads without a model build the ANCF cable of the options in the plane (Dim = 2, the paper's
// verdict) or in space (Dim = 3).

// The cable model of the options at alpha.
template <int Dim = 2>
CableModel<Dim> make_model(double alpha, const AnalysisOptions& options);
// A model from make_model moved to another alpha without rebuilding its matrices (for sweeps).
template <DiscreteChainModel Model>
Model model_at(const Model& model, double alpha);

// Stability of a non-trivial equilibrium found by shooting (its mode is e.mode). The statics start from the
// shooting shape; where Newton fails from there (high modes at high alpha, which turn sharply within an
// element) they start again from the arc start: the shape re-sampled on every node, slopes kept on each
// element's arc (see CableModel::from_equilibrium). Its ConvergenceError reports both failures.
template <int Dim = 2>
EquilibriumStability analyze_equilibrium(const shooting::Equilibrium& e, const AnalysisOptions& options);
// The same on a given model (make_model(e.alpha, options), or model_at of one).
template <DiscreteChainModel Model>
EquilibriumStability analyze_equilibrium(const Model& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options);
// From a given start only (e.g. a sweep's predicted equilibrium): it must have the model's dof.
template <DiscreteChainModel Model>
EquilibriumStability analyze_equilibrium(const Model& model, const shooting::Equilibrium& e,
                                         const AnalysisOptions& options, const Eigen::VectorXd& start);
// The fewest elements on which the tangent of e turns by at most kMaxTurnPerElement within one element: the
// largest curvature of the shape described finely (1e-5 of the length apart, some 40 samples across the
// sharpest corner at alpha = 1e4) times the length, over kMaxTurnPerElement.
int elements_to_follow(const shooting::Equilibrium& e, const shooting::ShootingOptions& shooting);
// The discrete branch point alpha_n^h of `model`'s mesh and stiffness, where its mode-n branch leaves the
// vertical state (above the continuum alpha_n: consistent-mass Ritz values converge from above). Near it
// the statics start from the shooting shape scaled to the discrete amplitude, and a point at or below it
// is a ConvergenceError naming alpha_n^h.
template <DiscreteChainModel Model>
double discrete_branch_point(const Model& model, int mode, const AnalysisOptions& options);
// Stability of the vertical state at alpha.
template <int Dim = 2>
EquilibriumStability analyze_vertical(double alpha, const AnalysisOptions& options);
// The same on a given model (make_model(alpha, options) or model_at of one).
template <DiscreteChainModel Model>
EquilibriumStability analyze_vertical(const Model& model, const AnalysisOptions& options);

}  // namespace helicoseir::ancf
