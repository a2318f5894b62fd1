#include "ancf/StaticSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/Errors.hpp"
#include "lumped/LumpedChainModel.hpp"

namespace helicoseir::ancf {

namespace {

double force_scale(const chain::ChainProperties& p) {
  return p.density * p.length * (p.gravity + p.omega * p.omega * p.length);
}

// Forces of order EA * eps carry a round-off error of order EA * machine epsilon: no residual below that
// floor (relative, as the tolerance) is meaningful, so it bounds the tolerance from below.
template <DiscreteChainModel Model>
double tolerance_with_floor(const Model& model, const StaticOptions& options) {
  const double floor = options.round_off_factor * std::numeric_limits<double>::epsilon() *
                       model.chain().axial_stiffness * model.elements() / force_scale(model.chain());
  return std::max(options.tolerance, floor);
}

struct NewtonOutcome {
  NewtonFailure failure = NewtonFailure::IterationLimit;
  int iterations = 0;
  double residual = 0.0;  // relative
  bool converged() const { return failure == NewtonFailure::None; }
};

template <DiscreteChainModel Model>
NewtonOutcome newton(const Model& model, Eigen::VectorXd& q, const StaticOptions& options);

// The floor bounds incoherent round-off, but a start that is the equilibrium of a nearby alpha is off
// coherently, along the soft lateral modes: on 400 beads it passes the floor for a change of alpha up to
// 5e-3 (the bead loads move by mu h y per unit of alpha) and would be returned unchanged. The Newton step dq
// from such a start removes that error (mode 4 at alpha 48.72 from 48.725's: 3.7e-5 to 1.1e-8), but the
// stiff springs' second-order stretch raises the residual (to 3.6e-3), which a line search refuses: the
// full step is taken and Newton goes on from it. When that fails, the start stands only if it met the
// tolerance itself (an exact start: the vertical state, whose tangent is singular at a branch point). One
// that merely passed the floor may be a neighbour's equilibrium: next to a branch point the amplitude grows
// as sqrt(alpha - alpha_n^h), so mode 5's from 55.7381 is a quarter of the one at 55.7454, and its
// spectrum there showed false flutter windows; it is a failure, which the callers meet with a better start.
template <DiscreteChainModel Model>
NewtonOutcome forced_step(const Model& model, Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                          const StaticOptions& options, NewtonOutcome start) {
  Eigen::VectorXd stepped = q - dq;
  StaticOptions rest = options;
  rest.min_iterations = 0;
  rest.max_iterations = options.max_iterations - start.iterations;
  NewtonOutcome after = newton(model, stepped, rest);
  start.failure = start.residual <= options.tolerance ? NewtonFailure::None : after.failure;
  if (!after.converged()) return start;
  q = std::move(stepped);
  after.iterations += start.iterations;
  return after;
}

// Newton from q (updated in place) with backtracking on |r|_2; at least options.min_iterations steps.
template <DiscreteChainModel Model>
NewtonOutcome newton(const Model& model, Eigen::VectorXd& q, const StaticOptions& options) {
  const double scale = force_scale(model.chain());
  const double tolerance = tolerance_with_floor(model, options);
  Eigen::SparseMatrix<double> k;
  BandedLdlt ldlt;
  Eigen::VectorXd r = model.static_residual(q);
  NewtonOutcome out;
  out.residual = r.lpNorm<Eigen::Infinity>() / scale;
  while (out.iterations < options.max_iterations) {
    if (!std::isfinite(out.residual)) {
      out.failure = NewtonFailure::ResidualNotFinite;
      return out;
    }
    const bool within = out.residual <= tolerance;
    if (within && out.iterations >= options.min_iterations) {
      out.failure = NewtonFailure::None;
      return out;
    }
    model.tangent_stiffness(q, k);
    if (out.iterations == 0) ldlt.analyzePattern(k);
    ldlt.factorize(k);
    ++out.iterations;
    if (ldlt.info() != Eigen::Success) {
      out.failure = NewtonFailure::SingularTangent;
      return out;
    }
    const Eigen::VectorXd dq = ldlt.solve(r);
    if (within) return forced_step(model, q, dq, options, out);
    const double norm0 = r.norm();
    double t = 1.0;
    Eigen::VectorXd trial = q - dq;
    Eigen::VectorXd r_trial = model.static_residual(trial);
    while (!(r_trial.norm() <= (1.0 - 1e-4 * t) * norm0) && t > 1.0 / 1024.0) {
      t *= 0.5;
      trial = q - t * dq;
      r_trial = model.static_residual(trial);
    }
    const bool stalled = !(r_trial.norm() < norm0);
    q = std::move(trial);
    r = std::move(r_trial);
    out.residual = r.lpNorm<Eigen::Infinity>() / scale;
    if (stalled) {
      out.failure = NewtonFailure::LineSearchStalled;
      return out;
    }
  }
  out.failure = out.residual <= tolerance ? NewtonFailure::None : NewtonFailure::IterationLimit;
  return out;
}

template <DiscreteChainModel Model>
Model with_axial_stiffness(const Model& model, double ea) {
  chain::ChainProperties p = model.chain();
  p.axial_stiffness = ea;
  return model.with_chain(p);
}

// Continuation in EA with step control, from `start` into `solution` (its counters accumulate). A soft cable
// turns the start's strain mismatch into small forces, so Newton converges there; each stiffer stage starts
// from the two-term extrapolation q(EA) = q_inf + c / EA through the last two solutions, exact to first
// order in the strain. The EA factor per stage is 10; a failed stage is retried with the square root of
// its factor (down to 1.1), which grows back after each success, and a failed first stage starts 10x softer
// (twice at most). Returns the last stage's outcome (converged at the target EA, or why it stopped) and
// sets failed_ea to that stage's EA.
template <DiscreteChainModel Model>
NewtonOutcome continue_in_ea(const Model& model, const Eigen::VectorXd& start, const StaticOptions& options,
                             StaticSolution& solution, double& failed_ea) {
  const double target = model.chain().axial_stiffness;
  double ea = std::min(target, force_scale(model.chain()) / options.initial_strain);
  double factor = 10.0;
  int softenings = 0;
  std::vector<std::pair<double, Eigen::VectorXd>> solved;
  NewtonOutcome last;
  last.failure = NewtonFailure::StageLimit;  // when no stage runs at all
  for (int stage = 0; stage < options.max_ea_stages; ++stage) {
    Eigen::VectorXd q = solved.empty() ? start : solved.back().second;
    if (solved.size() >= 2) {
      const auto& [ea1, q1] = solved[solved.size() - 2];
      const auto& [ea2, q2] = solved.back();
      q = q2 + (q2 - q1) * ((1.0 / ea - 1.0 / ea2) / (1.0 / ea2 - 1.0 / ea1));
    }
    last = newton(with_axial_stiffness(model, ea), q, options);
    solution.iterations += last.iterations;
    solution.residual = last.residual;
    ++solution.ea_stages;
    failed_ea = ea;
    if (last.converged() && ea == target) {
      solution.q = std::move(q);
      return last;
    }
    if (last.converged()) {
      solved.emplace_back(ea, std::move(q));
      factor = std::min(10.0, factor * factor);
      ea = std::min(target, ea * factor);
    } else if (solved.empty()) {
      if (++softenings > 2) break;
      ea /= 10.0;
    } else {
      factor = std::sqrt(factor);
      if (factor < 1.1) break;
      ea = std::min(target, solved.back().first * factor);
    }
  }
  if (last.converged()) last.failure = NewtonFailure::StageLimit;
  return last;
}

}  // namespace

const char* describe(NewtonFailure failure) {
  switch (failure) {
    case NewtonFailure::None: return "converged";
    case NewtonFailure::ResidualNotFinite: return "the residual is not finite";
    case NewtonFailure::SingularTangent: return "the tangent stiffness is singular";
    case NewtonFailure::LineSearchStalled: return "the line search found no decrease of the residual";
    case NewtonFailure::IterationLimit: return "the iteration limit was reached";
    case NewtonFailure::StageLimit: return "the stage limit was reached";
  }
  return "unknown";
}

template <DiscreteChainModel Model>
StaticSolution solve_static(const Model& model, const Eigen::VectorXd& start,
                            const StaticOptions& options) {
  if (start.size() != model.dof()) {
    throw InputError("the start vector has " + std::to_string(start.size()) + " coordinates; the model has " +
                     std::to_string(model.dof()));
  }
  StaticSolution solution;
  solution.q = start;
  StaticOptions direct_options = options;
  direct_options.max_iterations = std::min(options.max_iterations, options.direct_iterations);
  const NewtonOutcome direct = newton(model, solution.q, direct_options);
  solution.iterations = direct.iterations;
  solution.residual = direct.residual;
  if (direct.converged()) return solution;

  double failed_ea = 0.0;
  const NewtonOutcome o = continue_in_ea(model, start, options, solution, failed_ea);
  if (o.converged()) return solution;
  std::ostringstream msg;
  msg << "static equilibrium of the " << Model::kName << " (" << model.elements() << " elements, EA = "
      << model.chain().axial_stiffness << ") did not converge: directly " << describe(direct.failure)
      << " (relative residual " << direct.residual << " after " << direct.iterations
      << " Newton iterations); the EA continuation then failed at EA = " << failed_ea << " (after "
      << solution.ea_stages << " stages, " << describe(o.failure) << ", relative residual " << o.residual << " after "
      << o.iterations << " iterations).";
  throw ConvergenceError(msg.str());
}

namespace {

double omega_at(const chain::ChainProperties& p, double alpha) { return std::sqrt(alpha * p.gravity / p.length); }

// The bordered Newton step for (q, alpha) with the free-end radius fixed: K dq + f_alpha dalpha = -r,
// dy_free = -(y_free(q) - target), by block elimination with one factorization of K. The free end's position
// is linear in q (nodal coordinates), so y_free of the two solves is their free-end component.
template <DiscreteChainModel Model>
double bordered_step(const Model& model, const Eigen::VectorXd& q, double target, BandedLdlt& ldlt,
                     Eigen::SparseMatrix<double>& k, bool first, Eigen::VectorXd& r, Eigen::VectorXd& dq) {
  r = model.static_residual(q);
  // The residual is affine in alpha (the centrifugal load is alpha M P_radial q): one difference is exact.
  const Eigen::VectorXd f_alpha = model.with_omega(omega_at(model.chain(), model.chain().alpha() + 1.0))
                                      .static_residual(q) - r;
  model.tangent_stiffness(q, k);
  if (first) ldlt.analyzePattern(k);
  ldlt.factorize(k);
  if (ldlt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd a = ldlt.solve(r), b = ldlt.solve(f_alpha);
  const auto y_free = [&](const Eigen::VectorXd& v) { return model.free_end_position(v)[1]; };
  const double dalpha = (y_free(q) - target - y_free(a)) / y_free(b);
  dq = -a - b * dalpha;
  return dalpha;
}

}  // namespace

template <DiscreteChainModel Model>
AmplitudeSolution solve_static_at_amplitude(const Model& model, const Eigen::VectorXd& start,
                                            double y_free, const StaticOptions& options) {
  AmplitudeSolution out;
  out.q = start;
  out.alpha = model.chain().alpha();
  BandedLdlt ldlt;
  Eigen::SparseMatrix<double> k;
  Eigen::VectorXd r, dq;
  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    const Model at = model.with_omega(omega_at(model.chain(), out.alpha));
    const double dalpha = bordered_step(at, out.q, y_free, ldlt, k, out.iterations == 0, r, dq);
    out.residual = r.lpNorm<Eigen::Infinity>() / force_scale(at.chain());
    if (!std::isfinite(dalpha) || !(out.alpha + dalpha > 0.0)) {
      out.failure = std::isfinite(dalpha) ? NewtonFailure::LineSearchStalled : NewtonFailure::SingularTangent;
      return out;
    }
    if (out.residual <= tolerance_with_floor(at, options) &&
        std::abs(dalpha) <= 1e-13 * out.alpha) {
      out.failure = NewtonFailure::None;
      return out;
    }
    out.q += dq;
    out.alpha += dalpha;
  }
  return out;
}

// The statics of each model: the ANCF cable and the lumped chain (a second discretization for cross-checks).
#define HELICOSEIR_STATICS(MODEL)                                                                                  \
  template StaticSolution solve_static(const MODEL&, const Eigen::VectorXd&, const StaticOptions&);                 \
  template AmplitudeSolution solve_static_at_amplitude(const MODEL&, const Eigen::VectorXd&, double,                \
                                                       const StaticOptions&);
HELICOSEIR_STATICS(CableModel<2>)
HELICOSEIR_STATICS(CableModel<3>)
HELICOSEIR_STATICS(lumped::LumpedChainModel<2>)
HELICOSEIR_STATICS(lumped::LumpedChainModel<3>)
#undef HELICOSEIR_STATICS

}  // namespace helicoseir::ancf
