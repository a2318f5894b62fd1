#pragma once
// Central differences for the derivative checks of the test suites (in the spirit of Ceres'
// GradientChecker): an analytic gradient or Jacobian is compared with these, whose error is O(h^2) plus
// round-off of order eps * |f| / h, about 1e-10 relative with the default step for smooth functions.
#include <Eigen/Core>

namespace helicoseir::testing {

// d f / d x of a scalar function of a vector.
template <class Vector, class Function>
Vector numeric_gradient(const Function& f, const Vector& x, double h = 1e-6) {
  Vector g = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Vector plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    g[i] = (f(plus) - f(minus)) / (2.0 * h);
  }
  return g;
}

// d f / d x of a vector function: column i is the derivative along coordinate i.
template <class Vector, class Function>
Eigen::MatrixXd numeric_jacobian(const Function& f, const Vector& x, double h = 1e-6) {
  Eigen::MatrixXd j;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Vector plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::VectorXd column = (f(plus) - f(minus)) / (2.0 * h);
    if (i == 0) j.resize(column.size(), x.size());
    j.col(i) = column;
  }
  return j;
}

}  // namespace helicoseir::testing
