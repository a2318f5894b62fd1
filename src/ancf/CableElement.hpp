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
// Because the discrete projection is W-orthogonal (W: the weights), U = 1/2 EA eps^T W Pi eps and
//   dU/de = EA sum_g w_g eps_bar_g d eps_g,   d eps_g / de = s_i'(p_g) r'(p_g),
//   d^2U/de^2 = EA sum_g w_g (d eps_bar_g (d eps_g)^T + eps_bar_g s_i' s_j' I)   (symmetric).
template <int Dim>
class AxialElement {
 public:
  using Coordinates = Eigen::Matrix<double, 4 * Dim, 1>;
  using Matrix = Eigen::Matrix<double, 4 * Dim, 4 * Dim>;

  AxialElement(double axial_stiffness, double h, const Discretization& d);

  int points() const { return static_cast<int>(weight_.size()); }
  // The strain the energy uses (projected or pointwise) at each Gauss point.
  Eigen::VectorXd strains(const Coordinates& e) const;
  double energy(const Coordinates& e) const;
  Coordinates force(const Coordinates& e) const;
  Matrix tangent(const Coordinates& e) const;

 private:
  static constexpr int kMaxPoints = 5;
  using PointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxPoints, 1>;
  using Gradients = Eigen::Matrix<double, 4 * Dim, Eigen::Dynamic, 0, 4 * Dim, kMaxPoints>;
  // Pointwise strains, their gradients (columns) and the strains the energy uses, at the Gauss points.
  struct StrainState {
    PointVector pointwise;
    Gradients gradients;
    PointVector projected;
  };
  StrainState evaluate(const Coordinates& e) const;

  double axial_stiffness_;
  std::vector<std::array<double, 4>> slope_functions_;  // s_k' at each point
  PointVector weight_;                                  // Gauss weight times h
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPoints, kMaxPoints> projection_;  // Pi
};

extern template class AxialElement<2>;
extern template class AxialElement<3>;

}  // namespace helicoseir::ancf
