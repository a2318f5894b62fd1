#pragma once
// The ANCF cable of paper section 3 in the frame rotating with omega about the x axis (x down, along g).
// Each node carries its position r and its slope r' = dr/dp (p: undeformed arc length); an element
// interpolates them with cubic Hermite shape functions. The top node's position is fixed at the origin,
// its slope and everything below are the free coordinates q. With the consistent mass M the equations of
// motion in the rotating frame are
//   M q'' + static_residual(q) = -gamma M q'       (Rayleigh damping as in the paper)
// and static_residual is the gradient of potential_energy, so the planar problem is a gradient system:
// an equilibrium is stable iff tangent_stiffness is positive definite there.
//
// The spatial dimension is a template parameter: Dim = 2 is the paper's planar model; Dim = 3 uses the
// same element with the centrifugal load acting on the two components normal to the axis (a gyroscopic
// term belongs to the dynamics, not here).
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <vector>

#include "ancf/CableElement.hpp"
#include "ancf/DiscreteModel.hpp"
#include "chain/ChainProperties.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::ancf {

// The free coordinates are numbered node by node and an element couples only neighbouring nodes, so the
// mass and every tangent stiffness are banded: LDL^T in the natural order fills nothing outside the band,
// and a fill-reducing ordering (Eigen's default AMD) would only cost time.
using BandedLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;

template <int Dim>
class CableModel {
 public:
  static_assert(Dim == 2 || Dim == 3, "the cable lives in the plane or in space");
  using Vector = Eigen::VectorXd;
  using SparseMatrix = Eigen::SparseMatrix<double>;
  using Point = Eigen::Matrix<double, Dim, 1>;

  static constexpr int kDimension = Dim;
  static constexpr const char* kName = "ANCF cable";     // in messages: "the statics of the ANCF cable"
  static constexpr int kNodeCoordinates = 2 * Dim;           // r and r'
  static constexpr int kElementCoordinates = 4 * Dim;        // two nodes

  // Throws InputError for bad properties, a chain other than the uniform one (for now), or an element count
  // outside 1..kMaxElements.
  CableModel(const chain::ChainProperties& chain, int elements, Discretization d = {});
  // The same cable turning at another rate. Only the centrifugal part of the constant stiffness changes,
  // so this skips building the mass and the sparsity pattern, which is most of the constructor's work in a
  // sweep over alpha. Throws InputError for an omega out of range.
  CableModel with_omega(double omega) const;
  // The same mesh for another chain (all matrices rebuilt).
  CableModel with_chain(const chain::ChainProperties& chain) const;

  int elements() const { return elements_; }
  // Free coordinates: all nodal coordinates except the top position (the top slope is free).
  int dof() const { return dof_; }
  const chain::ChainProperties& chain() const { return chain_; }
  const Discretization& discretization() const { return discretization_; }
  double element_length() const { return element_length_; }

  // Consistent mass on the free coordinates.
  const SparseMatrix& mass() const { return mass_; }
  // The Coriolis forces of the rotating frame, -2 omega x r' per unit mass, as G q' on the left of the
  // equations of motion: G = 2 omega M J with J the rotation generator's matrix, skew-symmetric because M
  // acts alike on every component. Zero in the plane, where the Coriolis force is normal to the plane and
  // taken up by the planar constraint.
  SparseMatrix gyroscopic_matrix() const;

  // Q_e(q) - Q_gr - Q_cf(q); zero at a relative equilibrium.
  Vector static_residual(const Vector& q) const;
  // d static_residual / dq = dQ_e/dq - omega^2 M P_radial (symmetric).
  SparseMatrix tangent_stiffness(const Vector& q) const;
  // The same into an existing matrix with the model's sparsity pattern (no allocation after the first call).
  void tangent_stiffness(const Vector& q, SparseMatrix& out) const;
  // U_el + U_grav - 1/2 omega^2 * integral mu |r_radial|^2 dp.
  double potential_energy(const Vector& q) const;

  // Nodes on the curve of a (dimensionless) shooting equilibrium, unit tangents as slopes; with
  // `prestretch` the slopes are lengthened so that the Green strain carries the continuum tension. With
  // Slopes::Arc they are lengthened further, by 4 tan(theta / 4) / theta for an element whose tangent turns
  // by theta (the handle of the cubic closest to a circular arc). Where the shape turns sharply within an
  // element (high modes at high alpha) that cuts the start's spurious tensions several times (mode 2 at
  // alpha 20 on 64 elements: from up to 22 to 4.6 mu g l, the true tension is at most 1.4).
  // Throws InputError when the equilibrium's alpha differs from the model's.
  enum class Slopes { Unit, Arc };
  Vector from_equilibrium(const shooting::Equilibrium& e, bool prestretch = true, Slopes slopes = Slopes::Unit) const;
  // The straight vertical chain (the trivial equilibrium's shape), pre-stretched by its tension.
  Vector vertical_state() const;
  // q with its radial components (y, and z in space, of every position and slope) multiplied by `factor`:
  // a small-amplitude shape rescaled, its axial part (the stretch) untouched.
  Vector radially_scaled(const Vector& q, double factor) const;

  // The infinitesimal rotation about the axis applied to q: d/dphi of q rotated by phi, i.e. (y, z) ->
  // (-z, y) on every position and slope. Energy, residual and mass are invariant under the rotation, so
  // at an equilibrium it spans a null vector of the tangent stiffness. Zero in the plane (Dim = 2), which
  // has no rotation about the axis.
  Vector rotation_generator(const Vector& q) const;

  // 1 for the coordinates that are node positions, 0 for the slopes.
  Eigen::ArrayXd position_coordinates() const;
  // Positions of the nodes, top (the origin) first.
  std::vector<Point> node_positions(const Vector& q) const;
  Point free_end_position(const Vector& q) const;
  // Positions along the chain, `points_per_element` per element plus the free end.
  std::vector<Point> centerline(const Vector& q, int points_per_element) const;
  // EA * eps at the axial quadrature points, element by element, top to bottom.
  std::vector<double> quadrature_tensions(const Vector& q) const;
  // Undeformed arc length of each axial quadrature point (same order as quadrature_tensions).
  std::vector<double> quadrature_arc_lengths() const;

 private:
  using ElementVector = Eigen::Matrix<double, kElementCoordinates, 1>;
  using ElementMatrix = Eigen::Matrix<double, kElementCoordinates, kElementCoordinates>;

  // Free-coordinate index of local coordinate `local` of element `element`; -1 for the fixed top position.
  int free_index(int element, int local) const;
  ElementVector gather(const Vector& q, int element) const;
  void build_mass();
  void build_stiffness_pattern();
  // EI K_b - omega^2 M P_radial into the pattern's values.
  void fill_constant_stiffness();

  chain::ChainProperties chain_;
  Discretization discretization_;
  int elements_;
  int dof_;
  double element_length_;
  AxialElement<Dim> axial_;
  SparseMatrix mass_;
  Vector gravity_load_;              // Q_gr on the free coordinates
  SparseMatrix stiffness_pattern_;
  std::vector<int> value_slots_;     // element-local (a, b) -> position in stiffness_pattern_'s values
};

extern template class CableModel<2>;
extern template class CableModel<3>;

static_assert(DiscreteChainModel<CableModel<2>> && DiscreteChainModel<CableModel<3>>);

}  // namespace helicoseir::ancf
