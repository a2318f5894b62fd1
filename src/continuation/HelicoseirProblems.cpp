#include "continuation/HelicoseirProblems.hpp"

#include <cmath>
#include <limits>

namespace helicoseir::continuation {

const shooting::Shot& RememberingShooter::shoot(double tau0, double alpha) const {
  last_ = solver_.shoot(tau0, alpha);
  return *last_;
}

const shooting::Shot& RememberingShooter::shot(double tau0, double alpha) const {
  if (last_ && last_->tau0 == tau0 && last_->alpha == alpha) return *last_;
  return shoot(tau0, alpha);
}

shooting::Equilibrium RememberingShooter::summarize(double tau0, double alpha) const {
  return shooting::ShootingSolver::summarize(shot(tau0, alpha));
}

double VerticalStateProblem::parameter(double alpha) { return 2.0 * std::sqrt(alpha); }

Evaluation VerticalStateProblem::evaluate(const Eigen::VectorXd& u, double q) const {
  const shooting::Shot& shot = shooter_.shoot(u(0), alpha(q));
  return scalar_evaluation(shot.residual, shot.d_tau0, shot.d_alpha * 0.5 * q);
}

double VerticalStateProblem::branch_test(const Eigen::VectorXd&, double, const Evaluation& f,
                                         const Eigen::VectorXd&) const {
  return f.jacobian_u(0, 0);
}

double ModeBranchProblem::alpha(double p) { return std::exp(p); }
double ModeBranchProblem::parameter(double alpha) { return std::log(alpha); }

Evaluation ModeBranchProblem::evaluate(const Eigen::VectorXd& u, double p) const {
  const double a = alpha(p);
  const double y = u(0);
  const double tau0 = a * y;
  if (tau0 == 0.0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return scalar_evaluation(nan, nan, nan);
  }
  const shooting::Shot& shot = shooter_.shoot(tau0, a);
  // G = R / tau0 with tau0 = e^p y: chain rule for d/dy and d/dp at fixed y.
  const double g = shot.residual / tau0;
  const double g_tau0 = (shot.d_tau0 - g) / tau0;
  const double g_alpha = shot.d_alpha / tau0;
  return scalar_evaluation(g, g_tau0 * a, a * (g_alpha + g_tau0 * y));
}

// The tracer calls this right after the corrector's last evaluation, so the node count comes from the
// remembered shot at no cost.
bool ModeBranchProblem::admissible(const Eigen::VectorXd& u, double p) const {
  if (!mode_) return true;
  return u(0) > 0.0 && shooter_.shot(tau_free(u(0), p), alpha(p)).interior_sign_changes + 1 == *mode_;
}

}  // namespace helicoseir::continuation
