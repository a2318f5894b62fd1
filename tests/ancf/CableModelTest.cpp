// The assembled model: the mass and loads against exact integrals, the tangent's pattern, and the start from
// a shooting equilibrium (its derivatives and symmetries, in both dimensions, are in DiscreteModelTest).
#include <gtest/gtest.h>

#include <cmath>

#include "ancf/CableModel.hpp"
#include "common/Errors.hpp"
#include "support/ChainStates.hpp"

namespace helicoseir::ancf {
namespace {

using testing::curved_state;

chain::ChainProperties rotating_parameters() { return testing::soft_rotating_chain(); }

TEST(CableModel, CountsFreeCoordinates) {
  const CableModel<2> planar(chain::ChainProperties{}, 10);
  EXPECT_EQ(planar.dof(), 11 * 4 - 2);
  const CableModel<3> spatial(chain::ChainProperties{}, 10);
  EXPECT_EQ(spatial.dof(), 11 * 6 - 3);
}

TEST(CableModel, TangentInPlaceReusesThePattern) {
  const CableModel<2> model(rotating_parameters(), 6);
  const Eigen::VectorXd q = curved_state(model);
  Eigen::SparseMatrix<double> k;
  model.tangent_stiffness(q, k);
  const double* storage = k.valuePtr();
  model.tangent_stiffness(q, k);
  EXPECT_EQ(storage, k.valuePtr());
  EXPECT_LT((Eigen::MatrixXd(k) - Eigen::MatrixXd(model.tangent_stiffness(q))).norm(), 1e-12);
}

// A sweep moves one model through alpha instead of rebuilding it: the result must be the rebuilt model, bit
// for bit, or a sweep point and the same single point would differ.
TEST(CableModel, WithOmegaIsTheModelBuiltAtThatRate) {
  const CableModel<2> model(rotating_parameters(), 6);
  chain::ChainProperties faster = rotating_parameters();
  faster.omega = 5.5;
  const CableModel<2> built(faster, 6);
  const CableModel<2> moved = model.with_omega(faster.omega);
  const Eigen::VectorXd q = curved_state(model);
  EXPECT_EQ(moved.chain().omega, faster.omega);
  EXPECT_EQ(moved.static_residual(q), built.static_residual(q));
  EXPECT_EQ(Eigen::MatrixXd(moved.tangent_stiffness(q)), Eigen::MatrixXd(built.tangent_stiffness(q)));
  EXPECT_EQ(moved.potential_energy(q), built.potential_energy(q));
  EXPECT_THROW(model.with_omega(-1.0), InputError);
}

TEST(CableModel, GravityAndCentrifugalPotentialsMatchExactIntegrals) {
  chain::ChainProperties p = rotating_parameters();
  p.bending_stiffness = 0.0;
  const int n = 7;
  const double h = p.length / n;
  const CableModel<2> model(p, n);
  // The unstretched vertical chain (no elastic energy), shifted sideways by y0 below the top node.
  const double y0 = 0.3;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  for (int node = 0; node <= n; ++node) {
    if (node > 0) q[4 * node - 2] = p.length * node / n;
    if (node > 0) q[4 * node - 1] = y0;
    q[4 * node] = 1.0;
  }
  // Gravity: -mu g integral x dp = -mu g l^2 / 2. Centrifugal: -1/2 omega^2 mu integral y^2 dp, where the top
  // element carries y = y0 s3(xi) with integral s3^2 = 13 h / 35 and the others y = y0. The slope of the
  // top element is zero at both ends but y' is not: its axial strain is not zero, so remove it by EA -> 0.
  const double gravity = -p.density * p.gravity * p.length * p.length / 2.0;
  const double centrifugal =
      -0.5 * p.omega * p.omega * p.density * y0 * y0 * ((p.length - h) + 13.0 * h / 35.0);
  chain::ChainProperties soft = p;
  soft.axial_stiffness = 1e-300;
  EXPECT_NEAR(CableModel<2>(soft, n).potential_energy(q), gravity + centrifugal, 1e-12);
}

TEST(CableModel, StartsOnTheShootingCurve) {
  chain::ChainProperties p;
  p.omega = std::sqrt(5.0);
  const CableModel<2> model(p, 16);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(5.0, 1);
  const Eigen::VectorXd q = model.from_equilibrium(e, false);
  const auto end = model.free_end_position(q);
  EXPECT_NEAR(end[0], e.x_free, 1e-9);
  EXPECT_NEAR(end[1], e.y_free, 1e-9);
  // Unit tangents without pre-stretch.
  for (int node = 0; node <= 16; ++node) EXPECT_NEAR(q.segment<2>(4 * node).norm(), 1.0, 1e-6);
  // Pre-stretched slopes have |r'|^2 = 1 + 2 T / EA, at the top T = top tension.
  const Eigen::VectorXd stretched = model.from_equilibrium(e, true);
  EXPECT_NEAR(stretched.segment<2>(0).squaredNorm(), 1.0 + 2.0 * e.top_tension / p.axial_stiffness, 1e-9);
}

double max_abs_tension(const CableModel<2>& model, const Eigen::VectorXd& q) {
  double worst = 0.0;
  for (const double t : model.quadrature_tensions(q)) worst = std::max(worst, std::abs(t));
  return worst;
}

TEST(CableModel, ArcSlopesCutTheSpuriousTensionsOfASharplyTurningStart) {
  // Mode 2 at alpha = 20 on 64 elements: its tension is at most 1.4 mu g l, but unit slopes on the exact
  // nodal data give quadrature tensions up to 21.9 (measured); the arc slopes cut that to 4.6.
  chain::ChainProperties p;
  p.omega = std::sqrt(20.0);
  const CableModel<2> model(p, 64);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(20.0, 2, 8 * 64 + 1);
  const double unit = max_abs_tension(model, model.from_equilibrium(e));
  const double arc = max_abs_tension(model, model.from_equilibrium(e, true, CableModel<2>::Slopes::Arc));
  EXPECT_GT(unit, 10.0);
  EXPECT_LT(arc, 0.3 * unit);
  // The positions are the continuum's either way.
  const auto end = model.free_end_position(model.from_equilibrium(e, true, CableModel<2>::Slopes::Arc));
  EXPECT_NEAR(end[1], e.y_free, 1e-5);
}

TEST(CableModel, RejectsBadInput) {
  chain::ChainProperties p;
  EXPECT_THROW(CableModel<2>(p, 0), InputError);
  p.axial_stiffness = -1.0;
  EXPECT_THROW(CableModel<2>(p, 4), InputError);
  chain::ChainProperties spinning;
  spinning.omega = 1.0;
  const CableModel<2> model(spinning, 4);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(2.0, 1);
  EXPECT_THROW(model.from_equilibrium(e), InputError);  // alpha 2 vs the model's 1
}

}  // namespace
}  // namespace helicoseir::ancf
