#include "dynamics/GeneralizedAlpha.hpp"

#include <cmath>
#include <sstream>

#include "common/Errors.hpp"

namespace helicoseir::dynamics {

GeneralizedAlpha::GeneralizedAlpha(const MechanicalSystem& system, GeneralizedAlphaOptions options)
    : system_(system), options_(options) {
  const double rho = options.rho_infinity;
  if (!(rho >= 0.0 && rho <= 1.0)) {
    std::ostringstream m;
    m << "rho_infinity = " << rho << " is out of range: the spectral radius must lie in [0, 1]";
    throw InputError(m.str());
  }
  // Chung-Hulbert parameters: second order, and the given spectral radius at infinite step.
  alpha_m_ = (2.0 * rho - 1.0) / (rho + 1.0);
  alpha_f_ = rho / (rho + 1.0);
  gamma_ = 0.5 - alpha_m_ + alpha_f_;
  beta_ = 0.25 * (1.0 - alpha_m_ + alpha_f_) * (1.0 - alpha_m_ + alpha_f_);
}

State GeneralizedAlpha::initial_state(double t, Vector q, Vector v) const {
  const SparseMatrix& m = system_.mass();
  Eigen::SimplicialLLT<SparseMatrix> mass_solver(m);
  if (mass_solver.info() != Eigen::Success) {
    throw InputError("the mass matrix is not positive definite: the model has a zero-mass coordinate");
  }
  Vector rhs = -(system_.damping() * (m * v) + system_.force(q));
  if (const SparseMatrix* g = system_.gyroscopic()) rhs -= *g * v;
  Vector a = mass_solver.solve(rhs);
  return State{t, std::move(q), std::move(v), std::move(a)};
}

void GeneralizedAlpha::factorize(const SparseMatrix& effective, double h) {
  // A model that prunes exact zeros from K changes the pattern; only then is the analysis redone.
  const bool gyroscopic = system_.gyroscopic() != nullptr;
  if (effective.nonZeros() != analyzed_nonzeros_) {
    if (gyroscopic) {
      gyroscopic_solver_.analyzePattern(effective);
    } else {
      symmetric_solver_.analyzePattern(effective);
    }
    analyzed_nonzeros_ = effective.nonZeros();
  }
  if (gyroscopic) {
    gyroscopic_solver_.factorize(effective);
  } else {
    symmetric_solver_.factorize(effective);
  }
  if ((gyroscopic ? gyroscopic_solver_.info() : symmetric_solver_.info()) != Eigen::Success) {
    std::ostringstream m;
    m << "generalized-alpha: the effective matrix is singular at step h = " << h
      << "; try a smaller --max-step";
    throw ConvergenceError(m.str());
  }
}

Vector GeneralizedAlpha::solve(const Vector& rhs) const {
  return system_.gyroscopic() != nullptr ? Vector(gyroscopic_solver_.solve(rhs)) : Vector(symmetric_solver_.solve(rhs));
}

NewtonReport GeneralizedAlpha::step(const State& c, double h, State& next) {
  const SparseMatrix& m = system_.mass();
  const double damping = system_.damping();
  // Newmark relations give a_{n+1} and v_{n+1} as affine functions of q_{n+1}.
  const double da_dq = 1.0 / (beta_ * h * h);
  const double dv_dq = gamma_ / (beta_ * h);
  const Vector a_base = -(c.v / (beta_ * h) + (0.5 / beta_ - 1.0) * c.a);
  const Vector v_base = c.v + h * (1.0 - gamma_) * c.a + h * gamma_ * a_base;
  mass_coefficient_ = (1.0 - alpha_m_) * da_dq + damping * (1.0 - alpha_f_) * dv_dq;

  next.t = c.t + h;
  // Constant-velocity predictor: the algorithmic acceleration carries the unresolved stiff content, which
  // would throw a constant-acceleration predictor far off.
  next.q = c.q + h * c.v;
  NewtonReport report;
  for (report.iterations = 1; report.iterations <= options_.max_newton_iterations; ++report.iterations) {
    next.a = a_base + da_dq * (next.q - c.q);
    next.v = v_base + dv_dq * (next.q - c.q);
    const Vector q_f = (1.0 - alpha_f_) * next.q + alpha_f_ * c.q;
    const Vector inertia = (1.0 - alpha_m_) * next.a + alpha_m_ * c.a;
    const Vector velocity = (1.0 - alpha_f_) * next.v + alpha_f_ * c.v;
    Vector residual = m * (inertia + damping * velocity) + system_.force(q_f);
    SparseMatrix effective = (1.0 - alpha_f_) * system_.stiffness(q_f);
    effective += mass_coefficient_ * m;
    if (const SparseMatrix* g = system_.gyroscopic()) {
      residual += *g * velocity;
      effective += ((1.0 - alpha_f_) * dv_dq) * *g;
    }
    factorize(effective, h);
    const Vector dq = solve(-residual);
    next.q += dq;
    const double scale = std::max(1.0, next.q.lpNorm<Eigen::Infinity>());
    report.last_correction = dq.lpNorm<Eigen::Infinity>() / scale;
    if (!std::isfinite(report.last_correction)) break;
    if (report.last_correction <= options_.newton_tolerance) {
      next.a = a_base + da_dq * (next.q - c.q);
      next.v = v_base + dv_dq * (next.q - c.q);
      report.converged = true;
      return report;
    }
  }
  report.iterations = std::min(report.iterations, options_.max_newton_iterations);
  return report;
}

Vector GeneralizedAlpha::local_error(const State& current, const State& next, double h) const {
  const Vector raw = (h * h * (beta_ - 1.0 / 6.0)) * (next.a - current.a);
  return solve(mass_coefficient_ * (system_.mass() * raw));
}

}  // namespace helicoseir::dynamics
