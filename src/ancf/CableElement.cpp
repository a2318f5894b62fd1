#include "ancf/CableElement.hpp"

#include <cmath>

#include "common/Errors.hpp"

namespace helicoseir::ancf {

std::array<double, 4> hermite_values(double xi, double h) {
  const double xi2 = xi * xi;
  const double xi3 = xi2 * xi;
  return {1.0 - 3.0 * xi2 + 2.0 * xi3, h * (xi - 2.0 * xi2 + xi3), 3.0 * xi2 - 2.0 * xi3, h * (xi3 - xi2)};
}

std::array<double, 4> hermite_slopes(double xi, double h) {
  const double xi2 = xi * xi;
  return {(6.0 * xi2 - 6.0 * xi) / h, 1.0 - 4.0 * xi + 3.0 * xi2, (6.0 * xi - 6.0 * xi2) / h, 3.0 * xi2 - 2.0 * xi};
}

std::array<double, 4> hermite_curvatures(double xi, double h) {
  return {(12.0 * xi - 6.0) / (h * h), (6.0 * xi - 4.0) / h, (6.0 - 12.0 * xi) / (h * h), (6.0 * xi - 2.0) / h};
}

Eigen::Matrix4d hermite_mass(double mu, double h) {
  Eigen::Matrix4d m;
  m << 156.0, 22.0 * h, 54.0, -13.0 * h,
       22.0 * h, 4.0 * h * h, 13.0 * h, -3.0 * h * h,
       54.0, 13.0 * h, 156.0, -22.0 * h,
       -13.0 * h, -3.0 * h * h, -22.0 * h, 4.0 * h * h;
  return (mu * h / 420.0) * m;
}

Eigen::Matrix4d hermite_bending(double h) {
  // s'' is linear in xi, so the two-point rule integrates the products exactly.
  const QuadratureRule rule = gauss_legendre(2);
  Eigen::Matrix4d k = Eigen::Matrix4d::Zero();
  for (std::size_t g = 0; g < rule.xi.size(); ++g) {
    const auto c = hermite_curvatures(rule.xi[g], h);
    const Eigen::Vector4d v(c[0], c[1], c[2], c[3]);
    k += rule.weight[g] * h * v * v.transpose();
  }
  return k;
}

Eigen::Vector4d hermite_load(double mu, double h) {
  return mu * Eigen::Vector4d(h / 2.0, h * h / 12.0, h / 2.0, -h * h / 12.0);
}

QuadratureRule gauss_legendre(int points) {
  // Abscissae and weights on [-1, 1], mapped to [0, 1] below.
  static const std::array<std::vector<double>, 5> abscissae = {
      std::vector<double>{0.0},
      std::vector<double>{-0.5773502691896257645, 0.5773502691896257645},
      std::vector<double>{-0.7745966692414833770, 0.0, 0.7745966692414833770},
      std::vector<double>{-0.8611363115940525752, -0.3399810435848562648, 0.3399810435848562648,
                          0.8611363115940525752},
      std::vector<double>{-0.9061798459386639928, -0.5384693101056830910, 0.0, 0.5384693101056830910,
                          0.9061798459386639928}};
  static const std::array<std::vector<double>, 5> weights = {
      std::vector<double>{2.0},
      std::vector<double>{1.0, 1.0},
      std::vector<double>{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0},
      std::vector<double>{0.3478548451374538574, 0.6521451548625461426, 0.6521451548625461426,
                          0.3478548451374538574},
      std::vector<double>{0.2369268850561890875, 0.4786286704993664680, 0.5688888888888888889,
                          0.4786286704993664680, 0.2369268850561890875}};
  if (points < 1 || points > 5) {
    throw InputError("axial quadrature points = " + std::to_string(points) + " is out of range: use 1 to 5");
  }
  QuadratureRule rule;
  for (std::size_t g = 0; g < abscissae[points - 1].size(); ++g) {
    rule.xi.push_back(0.5 * (abscissae[points - 1][g] + 1.0));
    rule.weight.push_back(0.5 * weights[points - 1][g]);
  }
  return rule;
}

namespace {
// Legendre polynomial of degree k on [0, 1].
double shifted_legendre(int k, double xi) {
  const double t = 2.0 * xi - 1.0;
  switch (k) {
    case 0: return 1.0;
    case 1: return t;
    default: return 0.5 * (3.0 * t * t - 1.0);
  }
}
}  // namespace

void Discretization::validate() const {
  if (strain_degree != kPointwiseStrain && (strain_degree < 1 || strain_degree > 2)) {
    throw InputError("strain degree = " + std::to_string(strain_degree) +
                     " is out of range: use 1, 2 or -1 (pointwise Green strain)");
  }
  const int minimum = strain_degree == kPointwiseStrain ? 1 : strain_degree + 2;
  if (axial_quadrature_points < minimum || axial_quadrature_points > 5) {
    throw InputError("axial quadrature points = " + std::to_string(axial_quadrature_points) +
                     " is out of range: use " + std::to_string(minimum) + " to 5" +
                     (minimum > 1 ? " (the projected quartic strain needs an exact rule)" : ""));
  }
}

template <int Dim>
AxialElement<Dim>::AxialElement(double axial_stiffness, double h, const Discretization& d)
    : axial_stiffness_(axial_stiffness) {
  d.validate();
  const QuadratureRule rule = gauss_legendre(d.axial_quadrature_points);
  points_ = static_cast<int>(rule.xi.size());
  const bool pointwise = d.strain_degree == Discretization::kPointwiseStrain;
  moments_ = pointwise ? points_ : d.strain_degree + 1;
  slope_functions_.setZero();
  weight_.setZero();
  projection_.setZero();
  moment_weight_.setZero();
  moment_vectors_.setZero();
  for (int g = 0; g < points_; ++g) {
    const auto ds = hermite_slopes(rule.xi[g], h);
    slope_functions_.col(g) = Eigen::Vector4d(ds[0], ds[1], ds[2], ds[3]);
    weight_[g] = rule.weight[g] * h;
  }
  for (int j = 0; j < moments_; ++j) {
    moment_weight_[j] = pointwise ? weight_[j] : (2 * j + 1) * h;
    for (int g = 0; g < points_; ++g) {
      moment_vectors_(g, j) = pointwise ? (g == j ? 1.0 : 0.0) : rule.weight[g] * shifted_legendre(j, rule.xi[g]);
    }
  }
  if (pointwise) {
    projection_.topLeftCorner(points_, points_).setIdentity();
  } else {  // Pi = W^-1 sum_j c_j v_j v_j^T, the L2 projection onto the Legendre polynomials up to the degree
    for (int g = 0; g < points_; ++g) {
      for (int p = 0; p < points_; ++p) {
        for (int k = 0; k < moments_; ++k) {
          projection_(g, p) += (2 * k + 1) * shifted_legendre(k, rule.xi[g]) * shifted_legendre(k, rule.xi[p]) *
                               rule.weight[p];
        }
      }
    }
  }
  for (int j = 0; j < kMaxPoints; ++j) {
    moment_slopes_[j] = moment_vectors_.col(j).asDiagonal() * slope_functions_.transpose();
  }
  for (int g = 0; g < kMaxPoints; ++g) {
    slope_products_[g] = slope_functions_.col(g) * slope_functions_.col(g).transpose();
  }
}

template <int Dim>
typename AxialElement<Dim>::PointSlopes AxialElement<Dim>::slopes_at_points(const Coordinates& e) const {
  // e = {r1, r1', r2, r2'} is, column by column, the Dim x 4 matrix of the nodal blocks.
  return Eigen::Map<const Eigen::Matrix<double, Dim, 4>>(e.data()) * slope_functions_;
}

template <int Dim>
typename AxialElement<Dim>::PointVector AxialElement<Dim>::pointwise_strains(const PointSlopes& r) const {
  return 0.5 * (r.colwise().squaredNorm().transpose().array() - 1.0);
}

template <int Dim>
Eigen::VectorXd AxialElement<Dim>::strains(const Coordinates& e) const {
  return (projection_ * pointwise_strains(slopes_at_points(e))).head(points_);
}

template <int Dim>
double AxialElement<Dim>::energy(const Coordinates& e) const {
  const PointVector eps = pointwise_strains(slopes_at_points(e));
  const PointVector projected = projection_ * eps;
  return 0.5 * axial_stiffness_ * (weight_.array() * eps.array() * projected.array()).sum();
}

template <int Dim>
typename AxialElement<Dim>::Coordinates AxialElement<Dim>::force(const Coordinates& e) const {
  const PointSlopes r = slopes_at_points(e);
  const PointVector eps = pointwise_strains(r);
  MomentGradient f = MomentGradient::Zero();
  for (int j = 0; j < moments_; ++j) {
    f += (moment_weight_[j] * moment_vectors_.col(j).dot(eps)) * (r * moment_slopes_[j]);
  }
  Coordinates out;
  Eigen::Map<MomentGradient>(out.data()) = axial_stiffness_ * f;
  return out;
}

template <int Dim>
typename AxialElement<Dim>::Matrix AxialElement<Dim>::tangent(const Coordinates& e) const {
  const PointSlopes r = slopes_at_points(e);
  const PointVector eps = pointwise_strains(r);
  Matrix k = Matrix::Zero();
  PointVector weighted_moments = PointVector::Zero();  // EA c_j m_j
  for (int j = 0; j < moments_; ++j) {
    const MomentGradient dm = r * moment_slopes_[j];
    const Eigen::Map<const Coordinates> u(dm.data());
    weighted_moments[j] = axial_stiffness_ * moment_weight_[j] * moment_vectors_.col(j).dot(eps);
    k.noalias() += (axial_stiffness_ * moment_weight_[j]) * u * u.transpose();
  }
  // EA w_g eps_bar_g = EA sum_j c_j m_j v_j,g.
  const PointVector point_tensions = moment_vectors_ * weighted_moments;
  Eigen::Matrix4d geometric = Eigen::Matrix4d::Zero();
  for (int g = 0; g < points_; ++g) geometric += point_tensions[g] * slope_products_[g];
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      k.template block<Dim, Dim>(a * Dim, b * Dim).diagonal().array() += geometric(a, b);
    }
  }
  return k;
}

template class AxialElement<2>;
template class AxialElement<3>;

}  // namespace helicoseir::ancf
