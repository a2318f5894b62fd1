#pragma once
// The planar ANCF chain in the frame rotating with omega about the vertical x axis, as a MechanicalSystem:
//   M e'' + gamma M e' + Q_e(e) - Q_gr - Q_cf(e) = 0          (paper eq. 13 with Rayleigh damping)
// The in-plane problem has no Coriolis term (it is normal to the plane), so the rotating-frame energy
// 1/2 e'^T M e' + U_el + U_grav - 1/2 omega^2 integral mu y^2 is conserved when gamma = 0.
#include <vector>

#include "ancf/CableModel.hpp"
#include "dynamics/MechanicalSystem.hpp"

namespace helicoseir::dynamics {

class RotatingChain : public MechanicalSystem {
 public:
  // Keeps a reference to `model`, which must outlive the system. Throws InputError for gamma < 0.
  RotatingChain(const ancf::CableModel<2>& model, double damping);

  const ancf::CableModel<2>& model() const { return model_; }
  const SparseMatrix& mass() const override { return model_.mass(); }
  double damping() const override { return damping_; }
  Vector force(const Vector& q) const override { return model_.static_residual(q); }
  SparseMatrix stiffness(const Vector& q) const override { return model_.tangent_stiffness(q); }
  double potential_energy(const Vector& q) const override { return model_.potential_energy(q); }
  // Node positions only. The slopes r' carry the strain, and with it the axial vibrations of the almost
  // inextensible chain, orders of magnitude faster than the lateral motion and not meant to be resolved;
  // watching them would hold the step at the axial period during every fast swing.
  Eigen::ArrayXd error_weights() const override;

 private:
  const ancf::CableModel<2>& model_;
  double damping_;
};

// Signed distance of the free end from the axis.
double free_end_radius(const ancf::CableModel<2>& model, const Vector& q);

// Mode number of a shape: 1 + sign changes of y along the centerline below the top; a y smaller than
// `tiny` (relative to the length) counts as no sign.
int shape_mode(const ancf::CableModel<2>& model, const Vector& q, double tiny = 1e-9);

// Exponential rate of a(t) by least squares on log|a| over the samples where |a| lies in [lower, upper],
// up to the first time |a| exceeds upper (the end of the linear regime). NaN with fewer than 5 samples.
double fit_growth_rate(const std::vector<double>& t, const std::vector<double>& amplitude, double lower,
                       double upper);

// The linear prediction for a divergence lambda < 0 with damping gamma: the positive root of
// sigma^2 + gamma sigma + lambda = 0.
double predicted_growth_rate(double lambda, double damping);

}  // namespace helicoseir::dynamics
