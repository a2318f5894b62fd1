#pragma once
// Relative equilibria of the lumped chain and of the ANCF cable for the cross-checks: the statics the
// planar `stability` uses (ancf::analyze_equilibrium, from the shooting solution), on either model, in the
// plane or in space (where a planar start stays in the plane z = 0).
#include <utility>

#include <Eigen/Core>

#include "ancf/CableModel.hpp"
#include "ancf/EquilibriumStability.hpp"
#include "chain/ChainProperties.hpp"
#include "lumped/LumpedChainModel.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::testing {

template <class Model>
struct ModelState {
  Model model;
  Eigen::VectorXd q;
  double y_free = 0.0;
};

// Mode `mode` (0: the vertical state) of `model` at its alpha.
template <class Model>
ModelState<Model> equilibrium_of(Model model, int mode) {
  const ancf::AnalysisOptions options;
  const double alpha = model.chain().alpha();
  ancf::EquilibriumStability s = mode == 0 ? ancf::analyze_vertical(model, options)
                                           : ancf::analyze_equilibrium(model, shooting::ShootingSolver().solve(alpha, mode), options);
  return {std::move(model), std::move(s.q), s.y_free};
}

template <int Dim>
ModelState<lumped::LumpedChainModel<Dim>> lumped_state(double alpha, int mode, int beads, double axial_stiffness = 1e6) {
  return equilibrium_of(lumped::LumpedChainModel<Dim>(chain::dimensionless_chain(alpha, axial_stiffness), beads), mode);
}

inline ModelState<ancf::CableModel<3>> ancf_state(double alpha, int mode, int elements) {
  ancf::AnalysisOptions options;
  options.elements = elements;
  return equilibrium_of(ancf::make_model<3>(alpha, options), mode);
}

}  // namespace helicoseir::testing
