#pragma once
// The class of models the integrator advances: M q'' + (gamma M + G) q' + f(q) = 0 with a constant
// symmetric positive definite mass matrix M, mass-proportional (Rayleigh) damping gamma >= 0, a constant
// skew-symmetric gyroscopic matrix G (Coriolis forces; they do no work) and a conservative force
// f = dU/dq with an analytic tangent K = df/dq. The system only evaluates; steppers and drivers
// own the time stepping (the system / stepper / observer split of Boost.Odeint).
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace helicoseir::dynamics {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;

class MechanicalSystem {
 public:
  virtual ~MechanicalSystem() = default;
  virtual const SparseMatrix& mass() const = 0;
  // gamma in the damping force -gamma M q'.
  virtual double damping() const = 0;
  // G, or nullptr for a system without gyroscopic forces (then every matrix the stepper solves with is
  // symmetric).
  virtual const SparseMatrix* gyroscopic() const { return nullptr; }
  virtual Vector force(const Vector& q) const = 0;
  virtual SparseMatrix stiffness(const Vector& q) const = 0;
  // The same into `out`; a system whose tangent keeps one pattern overrides it to reuse out's storage
  // (the stepper assembles K in every Newton iteration).
  virtual void stiffness_into(const Vector& q, SparseMatrix& out) const { out = stiffness(q); }
  virtual double potential_energy(const Vector& q) const = 0;
  // Weight of each coordinate in the step-size control's error norm (0: not watched); all 1 by default.
  // A model whose unresolved stiff content sits in known coordinates can leave them out.
  virtual Eigen::ArrayXd error_weights() const { return Eigen::ArrayXd::Ones(dof()); }
  int dof() const { return static_cast<int>(mass().rows()); }
};

// Positions, velocities and (algorithmic) accelerations at time t.
struct State {
  double t = 0.0;
  Vector q, v, a;
};

double kinetic_energy(const MechanicalSystem& system, const Vector& v);
// Kinetic plus potential energy; conserved when gamma = 0 (G does no work).
double total_energy(const MechanicalSystem& system, const State& state);

}  // namespace helicoseir::dynamics
