#pragma once
// A second discretization of the rotating heavy chain, independent of the ANCF cable, for cross-checks
// (issue 12): N beads joined by N stiff axial springs, the top of the first spring fixed at the origin.
// The chain of length l is cut into N pieces of length h = l / N; bead j sits at the lower end of piece
// j and carries the mass of half of each piece next to it, mu h (the last bead, at the free end, mu h / 2;
// the top half of the first piece is carried by the support). Spring j, between bead j - 1 and bead j,
// has rest length h and stiffness EA / h, so that its tension is EA times its engineering strain.
// Frame and units as ancf::CableModel: rotating with omega about x (x down, along g), dimensionless with
// l = mu = g = 1 in the analyses. The potential is
//   U = sum_springs EA / (2 h) (|r_j - r_{j-1}| - h)^2 - sum_beads m_j g x_j - 1/2 omega^2 sum_beads m_j (y_j^2 + z_j^2)
// and the equations of motion in the rotating frame M q'' + G q' + grad U = 0 with the diagonal mass M and
// the Coriolis matrix G = 2 omega M J (J: (y, z) -> (-z, y) on every bead).
//
// It satisfies ancf::DiscreteChainModel (the statics, the modal analysis and the gyroscopic spectrum run
// on it unchanged; the concept lives in the ancf stage above this one, the check in its instantiations).
// The coordinates are grouped by bead, (x, y) in the plane and (x, y, z) in space, so that in space
// index % 3 == 2 is z, as the gyroscopic reduction expects. The beads carry no bending stiffness.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "chain/ChainProperties.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::lumped {

template <int Dim>
class LumpedChainModel {
 public:
  static_assert(Dim == 2 || Dim == 3, "the chain lives in the plane or in space");
  using Vector = Eigen::VectorXd;
  using SparseMatrix = Eigen::SparseMatrix<double>;
  using Point = Eigen::Matrix<double, Dim, 1>;

  static constexpr int kDimension = Dim;
  static constexpr const char* kName = "bead-spring chain";  // in messages, as ancf::CableModel's
  // Beads have no slopes: the model interface's two ways of sampling a curve's slopes start alike here.
  enum class Slopes { Unit, Arc };

  // Throws InputError for bad properties, a chain other than the uniform one, a bending stiffness (the
  // beads carry none) or a bead count outside 1..kMaxElements.
  LumpedChainModel(const chain::ChainProperties& chain, int beads);
  // The same chain turning at another rate (only the centrifugal diagonal changes).
  LumpedChainModel with_omega(double omega) const;
  LumpedChainModel with_chain(const chain::ChainProperties& chain) const;

  int beads() const { return beads_; }
  // The interface's element count: the springs, one per bead.
  int elements() const { return beads_; }
  int dof() const { return Dim * beads_; }
  const chain::ChainProperties& chain() const { return chain_; }
  double spring_length() const { return spring_length_; }

  // Diagonal: each bead's mass on each of its coordinates.
  const SparseMatrix& mass() const { return mass_; }
  // G = 2 omega M J (skew; zero in the plane, where the Coriolis force is normal to the plane).
  SparseMatrix gyroscopic_matrix() const;

  Vector static_residual(const Vector& q) const;            // grad U
  SparseMatrix tangent_stiffness(const Vector& q) const;    // its Hessian (symmetric)
  void tangent_stiffness(const Vector& q, SparseMatrix& out) const;  // into out, reusing its pattern
  double potential_energy(const Vector& q) const;

  Eigen::ArrayXd position_coordinates() const;              // every coordinate is a position
  std::vector<Point> node_positions(const Vector& q) const; // the top (the origin), then the beads
  Point free_end_position(const Vector& q) const;
  // Points along the straight springs, `points_per_element` per spring from its top, and the free end.
  std::vector<Point> centerline(const Vector& q, int points_per_element) const;
  std::vector<double> quadrature_tensions(const Vector& q) const;  // one per spring, top to bottom
  std::vector<double> quadrature_arc_lengths() const;              // the springs' midpoints (undeformed)

  // The discrete equilibrium next to a (dimensionless) shooting equilibrium: hung from the free end, its
  // radius found from the continuum's (see the .cpp). Without `prestretch`, the beads on the continuum
  // curve at s = j h. Throws InputError when the equilibrium's alpha differs from the model's.
  Vector from_equilibrium(const shooting::Equilibrium& e, bool prestretch = true, Slopes slopes = Slopes::Unit) const;
  // The straight vertical chain, each spring stretched by the weight below it: an exact equilibrium.
  Vector vertical_state() const;
  Vector radially_scaled(const Vector& q, double factor) const;  // y (and z) times factor
  // d/dphi of q rotated by phi about the axis: (y, z) -> (-z, y) on every bead; zero in the plane.
  Vector rotation_generator(const Vector& q) const;

 private:
  using Block = Eigen::Matrix<double, Dim, Dim>;
  // The spring from bead j - 1 (the origin for j = 0) to bead j.
  Point spring_vector(const Vector& q, int j) const;
  double tension(double length) const;
  void build_pattern();
  // Beads at s = j h on the curve; with `prestretch` each spring along its chord at the continuum tension.
  Vector beads_on_curve(const shooting::Equilibrium& e, bool prestretch) const;
  // q of the planar chain hung from its free end at radius y_free; returns the radius of its top.
  double hang_from_free_end(double y_free, Vector& q) const;
  // The centrifugal part -omega^2 m of the tangent, the configuration-independent part, into the pattern.
  void fill_constant_stiffness();
  // Position in the pattern's values of entry (row, col), which the pattern holds.
  int value_slot(int row, int col) const;

  chain::ChainProperties chain_;
  int beads_;
  double spring_length_;
  double spring_stiffness_;   // EA / h
  Vector bead_mass_;
  SparseMatrix mass_;
  SparseMatrix pattern_;      // the tangent's pattern, holding its constant part
};

extern template class LumpedChainModel<2>;
extern template class LumpedChainModel<3>;

}  // namespace helicoseir::lumped
