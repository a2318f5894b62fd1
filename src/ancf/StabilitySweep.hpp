#pragma once
// Stability along the branches: for each mode n, points alpha_n < alpha <= alpha_max equally spaced, each
// solved by shooting and then by the ANCF statics and eigen-solver; mode 0 is the vertical state on
// 0 < alpha <= alpha_max. Along a branch each discrete equilibrium starts from its continuum seed plus the
// seed-to-equilibrium correction extrapolated from the previous points, which keeps Newton short.
#include <functional>
#include <string>
#include <vector>

#include "ancf/EquilibriumStability.hpp"

namespace helicoseir::ancf {

struct SweepOptions {
  std::vector<int> modes;            // 0 = the vertical state, n >= 1 the branches
  double alpha_max = 50.0;
  int points = 50;                   // per branch
  AnalysisOptions analysis;
  void validate() const;             // InputError for an empty or out-of-range selection
};

// A sweep point whose shooting or statics did not converge (typically just above a branch point, where the
// discrete equilibrium's amplitude is small and Newton's region of convergence with it).
struct SweepFailure {
  enum class Kind {
    NotConverged,                    // shooting or statics did not converge (a numerical failure)
    ModeAbsent,                      // the discrete mode does not exist there (DiscreteModeAbsent)
  };
  double alpha;
  std::string reason;                // the ConvergenceError's message, for the reports
  Kind kind = Kind::NotConverged;
};

struct BranchStability {
  int mode = 0;
  double alpha_start = 0.0;          // alpha_n (0 for the vertical state): the branch exists above it
  std::vector<EquilibriumStability> points;  // the converged points; none when alpha_start >= alpha_max
  std::vector<SweepFailure> failures;        // the others
  double shooting_seconds = 0.0;
};

// A point that does not converge is recorded in its branch's failures and the sweep goes on.
// `progress` receives a short message per point (may be empty). Dim: the ANCF cable in the plane or in space.
template <int Dim = 2>
std::vector<BranchStability> sweep_stability(const SweepOptions& options,
                                             const std::function<void(const std::string&)>& progress = {});
// The same on another discretization (e.g. lumped::LumpedChainModel): each point on model_at(model, alpha),
// `model` at any alpha; options.analysis.elements is ignored (the model's own count holds).
template <DiscreteChainModel Model>
std::vector<BranchStability> sweep_stability(const Model& model, const SweepOptions& options,
                                             const std::function<void(const std::string&)>& progress = {});

// One point of a branch (mode 0: the vertical state). Where the statics do not converge from the point's
// own start (high modes at high alpha turn sharply within an element), the point is reached by a sweep
// along its branch from alpha_n, each point starting from its neighbours, as the sweeps do. Throws
// ConvergenceError with both diagnoses when that fails too. With options.refine_mesh_for_shape a point
// whose mesh is too coarse for its shape (MeshTooCoarse) is instead solved on the mesh that follows it,
// which the result's refined_from records: no continuation on the coarse mesh reaches those points (see
// kMaxTurnPerElement), so it is not tried first.
template <int Dim = 2>
EquilibriumStability analyze_mode(double alpha, int mode, const AnalysisOptions& options);
// The same on model_at(model, alpha) (`model` at any alpha).
template <DiscreteChainModel Model>
EquilibriumStability analyze_mode(const Model& model, double alpha, int mode, const AnalysisOptions& options);

}  // namespace helicoseir::ancf
