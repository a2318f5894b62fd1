#pragma once
// A discrete chain in the frame rotating with omega about the vertical x axis, as a MechanicalSystem:
//   M e'' + (gamma M + G) e' + Q_e(e) - Q_gr - Q_cf(e) = 0     (paper eq. 13 with Rayleigh damping)
// with the Coriolis matrix G of the model: zero in the plane (the Coriolis force is normal to it), 2 omega
// M J in space. G does no work, so the rotating-frame energy 1/2 e'^T M e' + U_el + U_grav
// - 1/2 omega^2 integral mu |r_radial|^2 is conserved when gamma = 0.
#include <vector>

#include "ancf/DiscreteModel.hpp"
#include "dynamics/MechanicalSystem.hpp"

namespace helicoseir::dynamics {

// gamma itself; InputError unless it is finite and >= 0.
double checked_damping(double damping);

template <ancf::DiscreteChainModel Model>
class RotatingChain : public MechanicalSystem {
 public:
  // Keeps a reference to `model`, which must outlive the system. Throws InputError for gamma < 0.
  RotatingChain(const Model& model, double damping)
      : model_(model), damping_(checked_damping(damping)), gyroscopic_(model.gyroscopic_matrix()) {}

  const Model& model() const { return model_; }
  const SparseMatrix& mass() const override { return model_.mass(); }
  double damping() const override { return damping_; }
  const SparseMatrix* gyroscopic() const override { return gyroscopic_.nonZeros() > 0 ? &gyroscopic_ : nullptr; }
  Vector force(const Vector& q) const override { return model_.static_residual(q); }
  SparseMatrix stiffness(const Vector& q) const override { return model_.tangent_stiffness(q); }
  void stiffness_into(const Vector& q, SparseMatrix& out) const override { model_.tangent_stiffness(q, out); }
  double potential_energy(const Vector& q) const override { return model_.potential_energy(q); }
  // Node positions only. The slopes r' carry the strain, and with it the axial vibrations of the almost
  // inextensible chain, orders of magnitude faster than the lateral motion and not meant to be resolved;
  // watching them would hold the step at the axial period during every fast swing.
  Eigen::ArrayXd error_weights() const override { return model_.position_coordinates(); }

 private:
  const Model& model_;
  double damping_;
  SparseMatrix gyroscopic_;
};

// Signed distance of the free end from the axis (its y in the plane of the shape).
template <ancf::DiscreteChainModel Model>
double free_end_radius(const Model& model, const Vector& q) {
  return model.free_end_position(q)[1];
}

// Mode number of a shape: 1 + sign changes of y along the centerline below the top; a y smaller than
// `tiny` (relative to the length) counts as no sign.
template <ancf::DiscreteChainModel Model>
int shape_mode(const Model& model, const Vector& q, double tiny = 1e-9);

// Exponential rate of a(t) by least squares on log|a| over the samples where |a| lies in [lower, upper],
// up to the first time |a| exceeds upper (the end of the linear regime). NaN with fewer than 5 samples.
double fit_growth_rate(const std::vector<double>& t, const std::vector<double>& amplitude, double lower,
                       double upper);

// The linear prediction for a divergence lambda < 0 with damping gamma: the positive root of
// sigma^2 + gamma sigma + lambda = 0.
double predicted_growth_rate(double lambda, double damping);

}  // namespace helicoseir::dynamics
