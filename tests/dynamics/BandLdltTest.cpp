// The band LDL^T against Eigen's dense LU on symmetric banded matrices, definite and indefinite, and its
// refusal of a zero pivot.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "dynamics/BandLdlt.hpp"

namespace helicoseir::dynamics {
namespace {

// A random symmetric matrix of half-bandwidth `width`, with `shift` added to its diagonal.
Eigen::MatrixXd banded(int n, int width, double shift, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    for (int i = k; i < std::min(n, k + width + 1); ++i) a(i, k) = a(k, i) = entry(generator);
    a(k, k) += shift;
  }
  return a;
}

void expect_solves(const Eigen::MatrixXd& a, int width) {
  const Eigen::SparseMatrix<double> sparse = a.sparseView();
  BandLdlt ldlt;
  ASSERT_TRUE(ldlt.factorize(sparse));
  EXPECT_EQ(ldlt.bandwidth(), width);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
  const Eigen::VectorXd x = ldlt.solve(rhs);
  const Eigen::VectorXd reference = a.partialPivLu().solve(rhs);
  const double condition = a.norm() * a.inverse().norm();
  EXPECT_LT((x - reference).norm(), 1e-13 * condition * reference.norm());
  EXPECT_LT((a * x - rhs).norm(), 1e-13 * a.norm() * x.norm());
}

TEST(BandLdlt, SolvesDefiniteAndIndefiniteBandedMatrices) {
  expect_solves(banded(60, 7, 8.0, 1), 7);   // diagonally dominant: positive definite
  expect_solves(banded(60, 7, -0.5, 2), 7);  // indefinite, as c M + K near an unstable state at a long step
  expect_solves(banded(40, 11, 0.0, 3), 11);
}

TEST(BandLdlt, HandlesTheNarrowestAndTheWidestBand) {
  expect_solves(banded(9, 0, 2.0, 4), 0);  // diagonal
  expect_solves(banded(9, 8, 5.0, 5), 8);  // full: a dense LDL^T
}

TEST(BandLdlt, RefusesAZeroPivot) {
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, 1.0, 0.0;  // nonsingular, but without pivoting the first pivot is zero
  BandLdlt ldlt;
  EXPECT_FALSE(ldlt.factorize(a.sparseView()));
}

}  // namespace
}  // namespace helicoseir::dynamics
