#pragma once
// States of a discrete chain for the model tests: a chain whose elastic, gravity and centrifugal forces
// are all of one order, and a smooth curve that is no equilibrium.
#include <cmath>

#include <Eigen/Core>

#include "chain/ChainProperties.hpp"

namespace helicoseir::testing {

inline chain::ChainProperties soft_rotating_chain() {
  chain::ChainProperties p;
  p.length = 1.3;
  p.density = 0.8;
  p.axial_stiffness = 50.0;     // soft, so that the elastic forces are not all of them
  p.bending_stiffness = 0.02;
  p.gravity = 9.81;
  p.omega = 3.0;
  return p;
}

// A smooth, slightly stretched curve through the origin; in space it also leaves the plane.
template <class Model>
Eigen::VectorXd curved_state(const Model& model) {
  constexpr int dim = Model::kDimension;
  const double l = model.chain().length;
  Eigen::VectorXd q(model.dof());
  for (int node = 0; node <= model.elements(); ++node) {
    const double s = l * node / model.elements();
    const double position[3] = {1.01 * s, 0.2 * std::sin(2.0 * s), 0.15 * s * s};
    const double slope[3] = {1.01, 0.4 * std::cos(2.0 * s), 0.3 * s};
    for (int c = 0; c < dim; ++c) {
      const int i = node * 2 * dim + c - dim;
      if (i >= 0) q[i] = position[c];
      q[node * 2 * dim + c] = slope[c];
    }
  }
  return q;
}

}  // namespace helicoseir::testing
