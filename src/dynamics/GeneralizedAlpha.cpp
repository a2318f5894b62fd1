#include "dynamics/GeneralizedAlpha.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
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

namespace {

// Where each stored entry of `part` sits in the values of `whole`, whose pattern contains part's.
std::vector<int> slots_in(const SparseMatrix& whole, const SparseMatrix& part) {
  std::vector<int> slots;
  slots.reserve(static_cast<std::size_t>(part.nonZeros()));
  const int* outer = whole.outerIndexPtr();
  const int* inner = whole.innerIndexPtr();
  for (Eigen::Index col = 0; col < part.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(part, col); it; ++it) {
      const int* hit = std::lower_bound(inner + outer[col], inner + outer[col + 1], static_cast<int>(it.row()));
      slots.push_back(static_cast<int>(hit - inner));
    }
  }
  return slots;
}

std::vector<int> pattern_of(const SparseMatrix& m) {
  std::vector<int> p(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1);
  p.insert(p.end(), m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
  return p;
}

// values[slots[k]] += factor * (k-th stored value of m), m in storage order.
void add_scaled(double* values, const std::vector<int>& slots, double factor, const SparseMatrix& m) {
  std::size_t k = 0;
  for (Eigen::Index col = 0; col < m.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(m, col); it; ++it) values[slots[k++]] += factor * it.value();
  }
}

}  // namespace

bool GeneralizedAlpha::stiffness_pattern_changed() const {
  const auto n = static_cast<std::size_t>(stiffness_.outerSize() + 1 + stiffness_.nonZeros());
  return !stiffness_.isCompressed() || stiffness_pattern_.size() != n ||
         !std::equal(stiffness_.outerIndexPtr(), stiffness_.outerIndexPtr() + stiffness_.outerSize() + 1,
                     stiffness_pattern_.begin()) ||
         !std::equal(stiffness_.innerIndexPtr(), stiffness_.innerIndexPtr() + stiffness_.nonZeros(),
                     stiffness_pattern_.begin() + stiffness_.outerSize() + 1);
}

void GeneralizedAlpha::build_effective_pattern() {
  stiffness_.makeCompressed();
  const SparseMatrix& m = system_.mass();
  SparseMatrix pattern = stiffness_ + m;
  if (const SparseMatrix* g = system_.gyroscopic()) pattern += *g;
  pattern.makeCompressed();
  effective_ = std::move(pattern);
  stiffness_pattern_ = pattern_of(stiffness_);
  stiffness_slots_ = slots_in(effective_, stiffness_);
  mass_slots_ = slots_in(effective_, m);
  if (const SparseMatrix* g = system_.gyroscopic()) gyroscopic_slots_ = slots_in(effective_, *g);
  analyzed_nonzeros_ = -1;  // a new pattern: analyze it again
}

void GeneralizedAlpha::assemble_effective(const Vector& q_f, double gyroscopic_coefficient) {
  system_.stiffness_into(q_f, stiffness_);
  if (stiffness_pattern_changed()) build_effective_pattern();
  // As (1 - alpha_f) K + c M + c_v G entry by entry: an entry of one term alone is that term's product.
  double* values = effective_.valuePtr();
  std::fill(values, values + effective_.nonZeros(), 0.0);
  add_scaled(values, stiffness_slots_, 1.0 - alpha_f_, stiffness_);
  add_scaled(values, mass_slots_, mass_coefficient_, system_.mass());
  if (const SparseMatrix* g = system_.gyroscopic()) add_scaled(values, gyroscopic_slots_, gyroscopic_coefficient, *g);
}

void GeneralizedAlpha::factorize(double h) {
  bool factorized = false;
  if (system_.gyroscopic() == nullptr) {
    factorized = symmetric_solver_.factorize(effective_);
  } else {
    if (analyzed_nonzeros_ != effective_.nonZeros()) {
      gyroscopic_solver_.analyzePattern(effective_);
      analyzed_nonzeros_ = effective_.nonZeros();
    }
    gyroscopic_solver_.factorize(effective_);
    factorized = gyroscopic_solver_.info() == Eigen::Success;
  }
  if (!factorized) {
    std::ostringstream m;
    m << "generalized-alpha: the effective matrix is singular at step h = " << h
      << "; try a smaller --max-step";
    throw ConvergenceError(m.str());
  }
}

Vector GeneralizedAlpha::solve(const Vector& rhs) const {
  return system_.gyroscopic() != nullptr ? Vector(gyroscopic_solver_.solve(rhs)) : symmetric_solver_.solve(rhs);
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
    if (const SparseMatrix* g = system_.gyroscopic()) residual += *g * velocity;
    assemble_effective(q_f, (1.0 - alpha_f_) * dv_dq);
    factorize(h);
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
