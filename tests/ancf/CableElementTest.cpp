// The element's integrals against independent quadrature, its forces against the energy gradient and its
// tangent against the force Jacobian, both by central differences.
#include <gtest/gtest.h>

#include "ancf/CableElement.hpp"
#include "support/FiniteDifference.hpp"
#include "common/Errors.hpp"

namespace helicoseir::ancf {
namespace {

TEST(Hermite, ReproducesStraightLinesExactly) {
  // r = a + b p is in the span: nodal values a, b, a + b h, b.
  const double h = 0.37;
  for (double xi : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const auto s = hermite_values(xi, h);
    const auto ds = hermite_slopes(xi, h);
    EXPECT_NEAR(s[0] + s[2], 1.0, 1e-15);
    EXPECT_NEAR(s[1] + s[3] + h * s[2], xi * h, 1e-15);
    EXPECT_NEAR(ds[0] + ds[2], 0.0, 1e-13);
    EXPECT_NEAR(ds[1] + ds[3] + h * ds[2], 1.0, 1e-14);
  }
}

TEST(Hermite, MassAndLoadMatchGaussQuadrature) {
  const double mu = 1.7, h = 0.23;
  const QuadratureRule rule = gauss_legendre(4);  // exact for the degree-6 products
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  Eigen::Vector4d load = Eigen::Vector4d::Zero();
  for (std::size_t g = 0; g < rule.xi.size(); ++g) {
    const auto s = hermite_values(rule.xi[g], h);
    const Eigen::Vector4d v(s[0], s[1], s[2], s[3]);
    m += mu * h * rule.weight[g] * v * v.transpose();
    load += mu * h * rule.weight[g] * v;
  }
  EXPECT_LT((m - hermite_mass(mu, h)).norm(), 1e-14);
  EXPECT_LT((load - hermite_load(mu, h)).norm(), 1e-15);
}

TEST(Hermite, BendingMatchesTheBeamStiffness) {
  const double h = 0.4;
  Eigen::Matrix4d k;
  k << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h, 2 * h * h,
      -6 * h, 4 * h * h;
  EXPECT_LT((hermite_bending(h) - k / (h * h * h)).norm(), 1e-11);
}

TEST(Gauss, IntegratesPolynomialsUpToDegree2nMinus1) {
  for (int n = 1; n <= 5; ++n) {
    const QuadratureRule rule = gauss_legendre(n);
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      double sum = 0.0;
      for (std::size_t g = 0; g < rule.xi.size(); ++g) sum += rule.weight[g] * std::pow(rule.xi[g], degree);
      EXPECT_NEAR(sum, 1.0 / (degree + 1), 1e-15) << n << " points, degree " << degree;
    }
  }
  EXPECT_THROW(gauss_legendre(6), InputError);
}

class AxialDerivatives : public ::testing::TestWithParam<int> {};

TEST_P(AxialDerivatives, ForceIsEnergyGradientAndTangentIsForceJacobian) {
  Discretization d;
  d.strain_degree = GetParam();
  const AxialElement<2> element(1e3, 0.3, d);
  AxialElement<2>::Coordinates e;
  e << 0.0, 0.0, 0.9, 0.2, 0.25, 0.1, 0.7, 0.6;  // a strained, curved element
  const auto force = element.force(e);
  const auto tangent = element.tangent(e);
  const auto energy = [&](const AxialElement<2>::Coordinates& x) { return element.energy(x); };
  const auto forces = [&](const AxialElement<2>::Coordinates& x) { return Eigen::VectorXd(element.force(x)); };
  EXPECT_LT((testing::numeric_gradient(energy, e) - force).norm(), 1e-7 * force.norm());
  EXPECT_LT((testing::numeric_jacobian(forces, e) - Eigen::MatrixXd(tangent)).norm(), 1e-7 * tangent.norm());
  EXPECT_LT((tangent - tangent.transpose()).norm(), 1e-12 * tangent.norm());
}

INSTANTIATE_TEST_SUITE_P(StrainModels, AxialDerivatives, ::testing::Values(Discretization::kPointwiseStrain, 1, 2));

TEST(AxialElement, ProjectedStrainOfAStraightStretchIsExact) {
  // A uniformly stretched straight element: eps = (1.01^2 - 1) / 2 everywhere, projected or not.
  const double stretch = 1.01, h = 0.5;
  AxialElement<2>::Coordinates e;
  e << 0.0, 0.0, stretch, 0.0, stretch * h, 0.0, stretch, 0.0;
  for (int degree : {Discretization::kPointwiseStrain, 1, 2}) {
    Discretization d;
    d.strain_degree = degree;
    const Eigen::VectorXd eps = AxialElement<2>(1.0, h, d).strains(e);
    for (double v : eps) EXPECT_NEAR(v, 0.5 * (stretch * stretch - 1.0), 1e-14);
  }
}

TEST(Discretization, RejectsOutOfRangeChoices) {
  Discretization d;
  d.strain_degree = 0;
  EXPECT_THROW(d.validate(), InputError);
  d.strain_degree = 1;
  d.axial_quadrature_points = 3;
  EXPECT_NO_THROW(d.validate());
  d.axial_quadrature_points = 2;  // too few to project the quartic strain exactly
  EXPECT_THROW(d.validate(), InputError);
}

}  // namespace
}  // namespace helicoseir::ancf
