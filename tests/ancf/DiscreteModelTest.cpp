// The discrete-model interface, checked for the plane and for space with one typed suite (as deal.II runs
// its dimension-templated code in 2D and 3D): residual = energy gradient and tangent = residual Jacobian
// (central differences), symmetry, the rotation about the axis, and the analyses written against the
// interface (statics, the vertical state's spectrum, a sweep, the undamped dynamics) giving in space what
// the planar model gives in its plane.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "ancf/CableModel.hpp"
#include "ancf/EquilibriumStability.hpp"
#include "ancf/StabilitySweep.hpp"
#include "ancf/StaticSolver.hpp"
#include "dynamics/GeneralizedAlpha.hpp"
#include "dynamics/RotatingChain.hpp"
#include "shooting/ContinuumReference.hpp"
#include "support/ChainStates.hpp"
#include "support/FiniteDifference.hpp"

namespace helicoseir::ancf {
namespace {

// q rotated by phi about the axis: (y, z) -> (y cos - z sin, y sin + z cos) on every block of three.
Eigen::VectorXd rotated(const Eigen::VectorXd& q, double phi) {
  Eigen::VectorXd r = q;
  for (int i = 0; i < q.size(); i += 3) {
    r[i + 1] = std::cos(phi) * q[i + 1] - std::sin(phi) * q[i + 2];
    r[i + 2] = std::sin(phi) * q[i + 1] + std::cos(phi) * q[i + 2];
  }
  return r;
}

// The planar state q2 embedded in space (z = 0).
Eigen::VectorXd embedded(const Eigen::VectorXd& q2) {
  Eigen::VectorXd q3 = Eigen::VectorXd::Zero(q2.size() / 2 * 3);
  for (int block = 0; block < q2.size() / 2; ++block) q3.segment<2>(3 * block) = q2.segment<2>(2 * block);
  return q3;
}

template <class Model>
class DiscreteModel : public ::testing::Test {};
using Dimensions = ::testing::Types<CableModel<2>, CableModel<3>>;
TYPED_TEST_SUITE(DiscreteModel, Dimensions);

TYPED_TEST(DiscreteModel, ResidualIsTheGradientOfThePotential) {
  const TypeParam model(testing::soft_rotating_chain(), 5);
  const Eigen::VectorXd q = testing::curved_state(model);
  const Eigen::VectorXd r = model.static_residual(q);
  const auto energy = [&](const Eigen::VectorXd& x) { return model.potential_energy(x); };
  EXPECT_LT((testing::numeric_gradient(energy, q) - r).norm(), 1e-7 * r.norm());
}

TYPED_TEST(DiscreteModel, TangentIsTheSymmetricJacobianOfTheResidual) {
  for (int degree : {Discretization::kPointwiseStrain, 1}) {
    Discretization d;
    d.strain_degree = degree;
    const TypeParam model(testing::soft_rotating_chain(), 4, d);
    const Eigen::VectorXd q = testing::curved_state(model);
    const Eigen::MatrixXd k(model.tangent_stiffness(q));
    const auto residual = [&](const Eigen::VectorXd& x) { return model.static_residual(x); };
    EXPECT_LT((testing::numeric_jacobian(residual, q) - k).norm(), 1e-7 * k.norm()) << "degree " << degree;
    EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
    const Eigen::MatrixXd m(model.mass());
    EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
  }
}

// In space every rotation about the axis maps states to states of the same energy, so the generator is
// orthogonal to the residual and, at an equilibrium, a null vector of the tangent. The plane has no such
// rotation about the axis, only the reflection y -> -y.
TYPED_TEST(DiscreteModel, TheRotationAboutTheAxisIsASymmetry) {
  const TypeParam model(testing::soft_rotating_chain(), 6);
  const Eigen::VectorXd q = testing::curved_state(model);
  if constexpr (TypeParam::kDimension == 2) {
    Eigen::VectorXd mirrored = q;
    for (int i = 1; i < q.size(); i += 2) mirrored[i] = -q[i];
    EXPECT_NEAR(model.potential_energy(mirrored), model.potential_energy(q), 1e-13 * std::abs(model.potential_energy(q)));
  } else {
    const Eigen::VectorXd g = model.rotation_generator(q);
    const double u = model.potential_energy(q);
    for (double phi : {0.3, 1.0, std::numbers::pi}) EXPECT_NEAR(model.potential_energy(rotated(q, phi)), u, 1e-12 * std::abs(u));
    const double h = 1e-6;
    EXPECT_LT((g - (rotated(q, h) - rotated(q, -h)) / (2.0 * h)).norm(), 1e-9 * q.norm());
    EXPECT_LT(std::abs(g.dot(model.static_residual(q))), 1e-11 * g.norm() * model.static_residual(q).norm());
    // The generator on the residual: R(rot(phi) q) = rot(phi) R(q), so the central difference of R along the
    // rotation of the state by +-h is J R. Its truncation error is h^2/6 |J^3 R| = h^2/6 |J R| (J^3 = -J on
    // (y, z)), 2e-13 |J R| at this h; the rounding of the two residuals, eps times their largest terms over h,
    // dominates and stays below 64 eps |R|_inf / h (7e-8 here; measured 3.5e-9, while a wrong sign or
    // component in J, or a residual that does not turn with the chain, errs by |J R|_inf = 1.9).
    const Eigen::VectorXd r = model.static_residual(q);
    const Eigen::VectorXd jr = model.rotation_generator(r);
    const Eigen::VectorXd along =
        (model.static_residual(rotated(q, h)) - model.static_residual(rotated(q, -h))) / (2.0 * h);
    const double eps = std::numeric_limits<double>::epsilon();
    EXPECT_LT((along - jr).lpNorm<Eigen::Infinity>(),
              h * h / 6.0 * jr.lpNorm<Eigen::Infinity>() + 64.0 * eps * r.lpNorm<Eigen::Infinity>() / h);
  }
}

// The mode-2 equilibrium at alpha = 14.7: the same in space as in the plane, and in space the rotation
// generator spans a null vector of the tangent stiffness there.
TYPED_TEST(DiscreteModel, StaticsFindTheShootingFormInTheirDimension) {
  const AnalysisOptions options;
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(14.7, 2);
  const TypeParam model = make_model<TypeParam::kDimension>(e.alpha, options);
  const StaticSolution s = solve_static(model, model.from_equilibrium(e));
  EXPECT_NEAR(model.free_end_position(s.q)[1], e.y_free, 2e-4);
  const CableModel<2> planar = make_model(e.alpha, options);
  const Eigen::VectorXd q2 = solve_static(planar, planar.from_equilibrium(e)).q;
  const Eigen::VectorXd reference = TypeParam::kDimension == 2 ? q2 : embedded(q2);
  EXPECT_LT((s.q - reference).lpNorm<Eigen::Infinity>(), 1e-12);
  if constexpr (TypeParam::kDimension == 3) {
    const Eigen::VectorXd g = model.rotation_generator(s.q);
    const Eigen::VectorXd kg = model.tangent_stiffness(s.q) * g;
    const Eigen::VectorXd mg = model.mass() * g;
    // The residual turns with the chain, R(rot q) = rot R(q), so K g = J R at every q: the tangent's
    // derivative along the rotation holds to round-off (J itself is checked on the residual's own change
    // along a rotation in TheRotationAboutTheAxisIsASymmetry; here R is at the solver's tolerance, below
    // the rounding of such a difference).
    const Eigen::VectorXd jr = model.rotation_generator(model.static_residual(s.q));
    EXPECT_LT((kg - jr).norm(), 1e-9 * mg.norm());
  }
}

// The vertical state's lateral spectrum alpha_k^h - alpha: once per lateral direction.
TYPED_TEST(DiscreteModel, VerticalSpectrumHasOneCopyPerLateralDirection) {
  constexpr int lateral = TypeParam::kDimension - 1;
  AnalysisOptions options;
  options.elements = 32;
  options.stability.eigenvalues = 4 * lateral;
  const double alpha = 10.0;
  const EquilibriumStability r = analyze_vertical<TypeParam::kDimension>(alpha, options);
  const std::vector<double> exact = shooting::ContinuumReference().vertical_eigenvalues(alpha, 4);
  ASSERT_EQ(r.modal.eigenvalues.size(), static_cast<std::size_t>(4 * lateral));
  for (int k = 0; k < 4; ++k) {
    for (int copy = 0; copy < lateral; ++copy) {
      EXPECT_NEAR(r.modal.eigenvalues[lateral * k + copy], exact[k], 2e-3 * (1.0 + std::abs(exact[k]))) << k;
    }
  }
  EXPECT_EQ(r.modal.unstable_count, 2 * lateral);  // alpha_1, alpha_2 < 10 < alpha_3
  EXPECT_EQ(r.modal.inertia_unstable, 2 * lateral);
}

// A sweep of the vertical state: every lateral direction of each mode born below alpha is unstable.
TYPED_TEST(DiscreteModel, SweepCountsEveryLateralDirection) {
  SweepOptions options;
  options.modes = {0};
  options.alpha_max = 20.0;
  options.points = 4;
  options.analysis.elements = 24;
  const BranchStability branch = sweep_stability<TypeParam::kDimension>(options).front();
  ASSERT_EQ(branch.points.size(), 4u);
  const shooting::ContinuumReference continuum;
  for (const EquilibriumStability& p : branch.points) {
    EXPECT_EQ(p.modal.unstable_count, (TypeParam::kDimension - 1) * continuum.modes_at(p.alpha)) << p.alpha;
  }
}

// Without damping the rotating-frame energy (kinetic plus effective potential) is an integral of motion.
TYPED_TEST(DiscreteModel, UndampedDynamicsConserveTheRotatingFrameEnergy) {
  chain::ChainProperties p = testing::soft_rotating_chain();
  p.axial_stiffness = 200.0;
  const TypeParam model(p, 6);
  const dynamics::RotatingChain<TypeParam> system(model, 0.0);
  dynamics::GeneralizedAlpha stepper(system, {.rho_infinity = 1.0, .newton_tolerance = 1e-12});
  dynamics::State state = stepper.initial_state(0.0, testing::curved_state(model), Eigen::VectorXd::Zero(model.dof()));
  const double e0 = dynamics::total_energy(system, state);
  for (int step = 0; step < 200; ++step) {
    dynamics::State next;
    ASSERT_TRUE(stepper.step(state, 1e-3, next).converged);
    state = next;
  }
  EXPECT_NEAR(dynamics::total_energy(system, state), e0, 1e-3 * std::abs(e0));
}

}  // namespace
}  // namespace helicoseir::ancf
