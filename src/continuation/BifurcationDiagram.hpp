#pragma once
// The helicoseir's bifurcation diagram: the vertical state traced in alpha with its branch points
// detected (never taken from the Bessel zeros), the branch of every requested mode switched onto at its
// branch point and traced to alpha_max (every accepted point keeps the mode's node count, or the step is
// retried smaller), folds detected, and labelled points (UZ) at user-given alpha located on every branch
// and refined by shooting at exactly that alpha; within 1e-2 (relative) of alpha_n a label is the shooting
// solver's solve() at that alpha, or the diagram fails naming it.
#include <functional>
#include <string>
#include <vector>

#include "continuation/Continuation.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::continuation {

struct DiagramSettings {
  int first_mode = 1;
  int last_mode = 5;
  double alpha_max = 200.0;
  std::vector<double> labels;   // alpha values of the UZ points
  int shape_samples = 201;      // shape points of each UZ equilibrium
  shooting::ShootingOptions shooting;
};

// Throws InputError naming the first offending setting and its valid range.
void validate(const DiagramSettings& settings);

struct DiagramBranchPoint {
  shooting::Equilibrium equilibrium;  // no shape samples
  double step = 0.0;                  // arclength step that reached it, in the branch's coordinates
  int newton_iterations = 0;
};

struct DiagramBranch {
  int mode = 0;  // 0: the vertical state
  std::vector<DiagramBranchPoint> points;  // alpha ascending; a mode branch starts at its branch point
};

struct DiagramSpecialPoint {
  SpecialType type;
  int mode = 0;                        // BP: the mode born there
  shooting::Equilibrium equilibrium;   // UZ points carry the shape
};

// "BP", "LP" or "UZ".
std::string type_code(SpecialType type);

struct BifurcationDiagram {
  std::vector<DiagramBranch> branches;                // the vertical state first, then modes ascending
  std::vector<DiagramSpecialPoint> special_points;    // BPs in alpha order, then each mode's LP and UZ
  int point_count() const;
};

using DiagramProgress = std::function<void(const std::string&)>;

// Where mode n's branch, born at alpha_n (as detected on the vertical state), reaches the free-end radius
// y_free by the normal form: alpha_n + (y_free / c_n)^2, off the branch by d_n-terms of O(y_free^4 / c_n^4)
// (shooting/NormalForm.hpp). The start of the branch switching.
double onset_alpha(int mode, double alpha_n, double y_free);

// Throws InputError for invalid settings, ConvergenceError (with a diagnosis and the options that reach
// what can be reached) when a branch cannot be traced, a branch point is missed, or a labelled point
// cannot be given to the shooting solver's accuracy bound (it is named).
BifurcationDiagram compute_diagram(const DiagramSettings& settings, const DiagramProgress& progress = {});

}  // namespace helicoseir::continuation
