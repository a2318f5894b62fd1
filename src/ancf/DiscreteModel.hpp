#pragma once
// What the analyses (statics, modal stability, sweeps, dynamics) need of a discretized chain, as a
// concept in the manner of Spectra's operator types: any class that provides these members can be solved,
// analysed and integrated, and the analyses are written against it, never against one discretization.
// CableModel<2> (the paper's planar ANCF) and CableModel<3> (the chain in space) provide it.
//
// Coordinates are the model's free coordinates q (dof of them); positions are in the chain's units with
// x along gravity and the radial components after it; tensions in the chain's force unit.
#include <concepts>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "chain/ChainProperties.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::ancf {

template <class M>
concept DiscreteChainModel = requires(const M& model, const Eigen::VectorXd& q, Eigen::SparseMatrix<double>& k,
                                      const shooting::Equilibrium& e, const chain::ChainProperties& chain,
                                      double x) {
  { M::kDimension } -> std::convertible_to<int>;  // 2: the rotating plane, 3: space
  { M::kName } -> std::convertible_to<const char*>;  // the discretization, for messages ("ANCF cable")
  typename M::Point;
  typename M::Slopes;                              // how a continuum curve's slopes are sampled
  { model.dof() } -> std::convertible_to<int>;
  { model.elements() } -> std::convertible_to<int>;
  { model.chain() } -> std::same_as<const chain::ChainProperties&>;
  { model.with_chain(chain) } -> std::same_as<M>;
  { model.with_omega(x) } -> std::same_as<M>;       // cheaper than with_chain when only omega changes
  // M q'' + G q' + static_residual(q) = 0 in the rotating frame; static_residual is the gradient of
  // potential_energy, G skew (Coriolis).
  { model.mass() } -> std::convertible_to<const Eigen::SparseMatrix<double>&>;
  { model.gyroscopic_matrix() } -> std::same_as<Eigen::SparseMatrix<double>>;  // G of M q'' + G q' + ...
  { model.static_residual(q) } -> std::same_as<Eigen::VectorXd>;
  { model.tangent_stiffness(q) } -> std::same_as<Eigen::SparseMatrix<double>>;
  model.tangent_stiffness(q, k);                   // into k, reusing its pattern
  { model.potential_energy(q) } -> std::convertible_to<double>;
  // Geometry and tension of a state.
  { model.position_coordinates() } -> std::same_as<Eigen::ArrayXd>;  // 1 where q is a position, else 0
  { model.node_positions(q) } -> std::same_as<std::vector<typename M::Point>>;
  { model.free_end_position(q) } -> std::same_as<typename M::Point>;
  { model.centerline(q, 4) } -> std::same_as<std::vector<typename M::Point>>;
  { model.quadrature_tensions(q) } -> std::same_as<std::vector<double>>;
  { model.quadrature_arc_lengths() } -> std::same_as<std::vector<double>>;
  // Starts from the continuum: a shooting equilibrium (with its slopes sampled one way or another), the
  // vertical state, a rescaled amplitude.
  { model.from_equilibrium(e, true, M::Slopes::Arc) } -> std::same_as<Eigen::VectorXd>;
  { model.vertical_state() } -> std::same_as<Eigen::VectorXd>;
  { model.radially_scaled(q, x) } -> std::same_as<Eigen::VectorXd>;
  // The symmetry: the infinitesimal rotation about the axis (zero in the plane).
  { model.rotation_generator(q) } -> std::same_as<Eigen::VectorXd>;
};

}  // namespace helicoseir::ancf
