#pragma once
// Relative equilibrium of the discrete cable: static_residual(q) = 0 by Newton's method with a
// backtracking line search on the residual norm (the equilibria of interest are saddles of the
// potential, so the energy is no merit function). When Newton stalls at the target EA it restarts from a
// softer cable and raises EA up to tenfold per stage, each stage starting from an extrapolation in 1/EA; a
// stage that fails is retried with a smaller factor, a first stage that fails with a softer cable.
#include "ancf/CableModel.hpp"

namespace helicoseir::ancf {

struct StaticOptions {
  double tolerance = 1e-10;         // on |residual|_inf / (mu l (g + omega^2 l)) ...
  double round_off_factor = 10.0;   // ... but never below this * machine epsilon * EA * elements / (mu l (g + omega^2 l))
  int max_iterations = 60;          // Newton iterations per continuation stage
  int min_iterations = 1;           // taken even from a start within the tolerance (see newton in the .cpp)
  int direct_iterations = 40;       // before Newton at the target EA gives way to the continuation (near a
                                    // branch point it converges, but slowly at first: 27 for mode 5 at 55.82)
  double initial_strain = 1e-2;     // the continuation starts where mu l (g + omega^2 l) / EA is this,
                                    // and multiplies EA by up to 10 per stage
  int max_ea_stages = 40;           // continuation stages, failed ones included
};

// Why a Newton run stopped short of the tolerance (the outcome's status; messages are built from it).
enum class NewtonFailure {
  None,                  // converged
  ResidualNotFinite,
  SingularTangent,
  LineSearchStalled,     // no decrease of the residual along the Newton direction
  IterationLimit,
  StageLimit,            // the EA continuation used up its stages
};
const char* describe(NewtonFailure failure);

struct StaticSolution {
  Eigen::VectorXd q;
  int iterations = 0;               // Newton iterations over all stages
  int ea_stages = 0;                // 0: converged at the target EA directly
  double residual = 0.0;            // relative, as the tolerance
};

// Throws ConvergenceError with the residual, iterations and the stage it failed at.
template <DiscreteChainModel Model>
StaticSolution solve_static(const Model& model, const Eigen::VectorXd& start,
                            const StaticOptions& options = {});

// A point of the discrete branch parametrized by its free-end radius instead of alpha: Newton on (q, alpha)
// with y_free(q) fixed. Near a branch point, where K at fixed alpha is nearly singular in the amplitude
// direction and plain Newton falls onto the vertical state, this bordered problem stays regular. `model`
// gives the starting alpha. Does not throw: `converged` says whether it met the statics tolerance.
struct AmplitudeSolution {
  Eigen::VectorXd q;
  double alpha = 0.0;
  int iterations = 0;
  double residual = 0.0;   // relative, as StaticOptions::tolerance
  NewtonFailure failure = NewtonFailure::IterationLimit;
  bool converged() const { return failure == NewtonFailure::None; }
};
template <DiscreteChainModel Model>
AmplitudeSolution solve_static_at_amplitude(const Model& model, const Eigen::VectorXd& start,
                                            double y_free, const StaticOptions& options = {});

}  // namespace helicoseir::ancf
