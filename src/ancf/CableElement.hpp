#pragma once
// One cable element of undeformed length h (paper Fig. 2): nodal coordinates e = {r1, r1', r2, r2'},
// each block Dim components, interpolated as r(p) = sum_k s_k(p) e_k with the cubic Hermite functions
// s_k of paper eq. (12). Only the element-level integrals live here; CableModel assembles them.
#include <Eigen/Core>
#include <array>
#include <vector>

namespace helicoseir::ancf {

// How the element carries its axial energy. With the pointwise Green strain integrated exactly
// (5 Gauss points) a curved cubic element cannot stay inextensible everywhere and locks at high EA:
// spurious compression inside the elements, wrong equilibria. Fewer plain Gauss points (2) cure the locking
// but leave zero-energy modes with no geometric stiffness (spurious divergences at -omega^2). The default
// replaces the strain by its L2 projection onto polynomials of degree `strain_degree` per element (an
// assumed-strain element): fewer constraints, hence no locking, and the geometric stiffness stays exact.
// (Degree 0, a constant strain per element, is excluded: it leaves an axial zero-energy mode.)
struct Discretization {
  static constexpr int kPointwiseStrain = -1;
  int strain_degree = 1;              // 1 or 2, or kPointwiseStrain for the plain Green strain
  int axial_quadrature_points = 5;    // Gauss-Legendre points per element for the axial energy, 1..5

  void validate() const;              // InputError for a degree or point count out of range
};


// Shape functions of the paper, their first and second derivatives with respect to p at xi = p / h.
std::array<double, 4> hermite_values(double xi, double h);
std::array<double, 4> hermite_slopes(double xi, double h);
std::array<double, 4> hermite_curvatures(double xi, double h);

// The scalar 4x4 blocks of the element matrices (each multiplies the Dim x Dim identity):
// mu * integral s_i s_j dp (paper's mass matrix), integral s_i'' s_j'' dp, and mu * integral s_i dp.
Eigen::Matrix4d hermite_mass(double mu, double h);
Eigen::Matrix4d hermite_bending(double h);
Eigen::Vector4d hermite_load(double mu, double h);

// Gauss-Legendre rule on [0, 1] with n = 1..5 points: abscissae xi and weights summing to 1.
struct QuadratureRule {
  std::vector<double> xi;
  std::vector<double> weight;
};
QuadratureRule gauss_legendre(int points);

// Axial part of the element: U = 1/2 EA integral eps_bar^2 dp with the Green strain eps = (r'.r' - 1) / 2
// or its projection eps_bar = Pi eps (see Discretization), on the Gauss points of the discretization.
// Because the discrete projection is W-orthogonal (W: the weights), U = 1/2 EA eps^T W Pi eps, and W Pi is a
// constant symmetric matrix of low rank: sum_j c_j v_j v_j^T over the Legendre moments j <= degree
// (v_j = omega L_j at the points, c_j = (2 j + 1) h), or W itself for the pointwise strain (v_j unit vectors,
// c_j = w_j). With the strain moments m_j = v_j^T eps, U = 1/2 EA sum_j c_j m_j^2, so
//   dU/de = EA sum_j c_j m_j dm_j,   dm_j = sum_g v_j,g s'(p_g) (x) r'(p_g),
//   d^2U/de^2 = EA sum_j c_j dm_j dm_j^T + EA sum_g w_g eps_bar_g s'(p_g) s'(p_g)^T (x) I   (symmetric):
// the material tangent is a sum of degree + 1 outer products, which the Newton loops of statics and
// dynamics evaluate for every element in every iteration.
template <int Dim>
class AxialElement {
 public:
  using Coordinates = Eigen::Matrix<double, 4 * Dim, 1>;
  using Matrix = Eigen::Matrix<double, 4 * Dim, 4 * Dim>;

  AxialElement(double axial_stiffness, double h, const Discretization& d);

  int points() const { return points_; }
  // The strain the energy uses (projected or pointwise) at each Gauss point.
  Eigen::VectorXd strains(const Coordinates& e) const;
  // From eps^T W Pi eps, independently of the moments that force and tangent use.
  double energy(const Coordinates& e) const;
  Coordinates force(const Coordinates& e) const;
  Matrix tangent(const Coordinates& e) const;

 private:
  // Every point-indexed array has kMaxPoints entries; the points beyond the rule's carry zero slopes and
  // zero weights, so they add exact zeros and every product has a fixed size.
  static constexpr int kMaxPoints = 5;
  using PointVector = Eigen::Matrix<double, kMaxPoints, 1>;
  using PointSlopes = Eigen::Matrix<double, Dim, kMaxPoints>;  // r'(p_g), column by point
  using MomentGradient = Eigen::Matrix<double, Dim, 4>;   // dm_j, column k: the block of e_k
  PointSlopes slopes_at_points(const Coordinates& e) const;
  PointVector pointwise_strains(const PointSlopes& r) const;

  double axial_stiffness_;
  int points_;
  int moments_;                                      // degree + 1, or the points for the pointwise strain
  Eigen::Matrix<double, 4, kMaxPoints> slope_functions_;  // s_k'(p_g), column by point
  PointVector weight_;                               // Gauss weight times h
  Eigen::Matrix<double, kMaxPoints, kMaxPoints> projection_;  // Pi
  Eigen::Matrix<double, kMaxPoints, 1> moment_weight_;        // c_j
  Eigen::Matrix<double, kMaxPoints, kMaxPoints> moment_vectors_;  // v_j, column by moment
  // Entry (g, k) of moment j: v_j,g s_k'(p_g), so that dm_j = slopes_at_points(e) * moment_slopes_[j].
  std::array<Eigen::Matrix<double, kMaxPoints, 4>, kMaxPoints> moment_slopes_;
  std::array<Eigen::Matrix4d, kMaxPoints> slope_products_;  // s'(p_g) s'(p_g)^T
};

extern template class AxialElement<2>;
extern template class AxialElement<3>;

}  // namespace helicoseir::ancf
