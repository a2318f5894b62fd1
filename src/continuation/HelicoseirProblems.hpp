#pragma once
// The helicoseir's equilibria R(tau0, alpha) = 0 (shooting residual) as continuation problems, in
// coordinates that keep the arclength well scaled over alpha in [1/4, 1e4]:
//   - the vertical state tau0 = 0 in q = 2 sqrt(alpha): its linear test function dR/dtau0 behaves like
//     J0(q), so consecutive branch points are about pi apart in q for every n and a step bounded by 1
//     cannot jump over two of them;
//   - a non-trivial branch in the free-end radius y = tau0 / alpha (bounded by 1) and p = log(alpha),
//     with the deflated residual R / tau0, which removes the vertical root: near a branch point the
//     branch is then a regular curve p ~ p_n + c y^2 instead of a pitchfork crossing the vertical state.
// Both remember their last shot: the corrector's last evaluation is the accepted point's, so the
// equilibrium quantities of a traced point cost no new integration (except after a step that held a
// special point, whose location shot since).
#include <optional>

#include "continuation/Continuation.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::continuation {

// The solver with a memory of one shot. Not shareable between threads.
class RememberingShooter {
 public:
  explicit RememberingShooter(const shooting::ShootingSolver& solver) : solver_(solver) {}
  const shooting::Shot& shoot(double tau0, double alpha) const;
  // The remembered shot when it was taken at (tau0, alpha), else a new one.
  const shooting::Shot& shot(double tau0, double alpha) const;
  shooting::Equilibrium summarize(double tau0, double alpha) const;

 private:
  const shooting::ShootingSolver& solver_;
  mutable std::optional<shooting::Shot> last_;
};

class VerticalStateProblem : public Problem {
 public:
  explicit VerticalStateProblem(const shooting::ShootingSolver& solver) : shooter_(solver) {}
  static double alpha(double q) { return 0.25 * q * q; }
  static double parameter(double alpha);

  int dimension() const override { return 1; }
  Evaluation evaluate(const Eigen::VectorXd& u, double q) const override;
  // dR/dtau0 at tau0 = 0: the linearized problem's characteristic function, zero exactly at alpha_n.
  double branch_test(const Eigen::VectorXd& u, double q, const Evaluation& f,
                     const Eigen::VectorXd& tangent) const override;
  shooting::Equilibrium equilibrium(const Point& p) const { return shooter_.summarize(0.0, alpha(p.lambda)); }

 private:
  RememberingShooter shooter_;
};

class ModeBranchProblem : public Problem {
 public:
  // With a mode, a point is admissible only with that mode's node count and y > 0: a corrector that
  // lands on a neighbouring branch (they pass within a step of each other at high modes) is rejected.
  explicit ModeBranchProblem(const shooting::ShootingSolver& solver, std::optional<int> mode = std::nullopt)
      : shooter_(solver), mode_(mode) {}
  static double alpha(double p);
  static double parameter(double alpha);
  static double tau_free(double y, double p) { return alpha(p) * y; }

  int dimension() const override { return 1; }
  // Not finite on the vertical state y = 0, where the deflated residual is 0/0.
  Evaluation evaluate(const Eigen::VectorXd& u, double p) const override;
  bool admissible(const Eigen::VectorXd& u, double p) const override;
  shooting::Equilibrium equilibrium(const Point& p) const {
    return shooter_.summarize(tau_free(p.u(0), p.lambda), alpha(p.lambda));
  }

 private:
  RememberingShooter shooter_;
  std::optional<int> mode_;
};

}  // namespace helicoseir::continuation
