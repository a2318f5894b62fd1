#pragma once
// Small mechanical systems with known solutions for testing the integrators.
#include <cmath>

#include "dynamics/MechanicalSystem.hpp"

namespace helicoseir::dynamics::testing {

// M q'' + gamma M q' + K q = 0 with constant matrices.
class LinearSystem : public MechanicalSystem {
 public:
  LinearSystem(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness, double damping)
      : mass_(mass.sparseView()), stiffness_(stiffness.sparseView()), damping_(damping) {}
  const SparseMatrix& mass() const override { return mass_; }
  double damping() const override { return damping_; }
  Vector force(const Vector& q) const override { return stiffness_ * q; }
  SparseMatrix stiffness(const Vector&) const override { return stiffness_; }
  double potential_energy(const Vector& q) const override { return 0.5 * q.dot(stiffness_ * q); }

 private:
  SparseMatrix mass_, stiffness_;
  double damping_;
};

// Pendulum q'' + gamma q' + w^2 sin q = 0.
class Pendulum : public MechanicalSystem {
 public:
  Pendulum(double w, double damping) : w2_(w * w), damping_(damping) {
    mass_.resize(1, 1);
    mass_.insert(0, 0) = 1.0;
  }
  const SparseMatrix& mass() const override { return mass_; }
  double damping() const override { return damping_; }
  Vector force(const Vector& q) const override { return Vector::Constant(1, w2_ * std::sin(q[0])); }
  SparseMatrix stiffness(const Vector& q) const override {
    SparseMatrix k(1, 1);
    k.insert(0, 0) = w2_ * std::cos(q[0]);
    return k;
  }
  double potential_energy(const Vector& q) const override { return w2_ * (1.0 - std::cos(q[0])); }

 private:
  SparseMatrix mass_;
  double w2_, damping_;
};

// Underdamped q'' + gamma q' + w^2 q = 0 from q(0) = q0, q'(0) = 0.
inline double damped_oscillator(double t, double w, double gamma, double q0) {
  const double wd = std::sqrt(w * w - 0.25 * gamma * gamma);
  return q0 * std::exp(-0.5 * gamma * t) * (std::cos(wd * t) + 0.5 * gamma / wd * std::sin(wd * t));
}

}  // namespace helicoseir::dynamics::testing
