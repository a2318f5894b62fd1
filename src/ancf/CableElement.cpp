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
  const int n = static_cast<int>(rule.xi.size());
  weight_.resize(n);
  for (int g = 0; g < n; ++g) {
    slope_functions_.push_back(hermite_slopes(rule.xi[g], h));
    weight_[g] = rule.weight[g] * h;
  }
  projection_.setIdentity(n, n);
  if (d.strain_degree == Discretization::kPointwiseStrain) return;
  projection_.setZero(n, n);
  for (int g = 0; g < n; ++g) {
    for (int p = 0; p < n; ++p) {
      for (int k = 0; k <= d.strain_degree; ++k) {
        projection_(g, p) += (2 * k + 1) * shifted_legendre(k, rule.xi[g]) * shifted_legendre(k, rule.xi[p]) *
                             rule.weight[p];
      }
    }
  }
}

template <int Dim>
typename AxialElement<Dim>::StrainState AxialElement<Dim>::evaluate(const Coordinates& e) const {
  const int n = points();
  StrainState st;
  st.pointwise.resize(n);
  st.gradients.resize(4 * Dim, n);
  for (int g = 0; g < n; ++g) {
    const auto& ds = slope_functions_[g];
    Eigen::Matrix<double, Dim, 1> r = Eigen::Matrix<double, Dim, 1>::Zero();
    for (int k = 0; k < 4; ++k) r += ds[k] * e.template segment<Dim>(k * Dim);
    st.pointwise[g] = 0.5 * (r.squaredNorm() - 1.0);
    for (int k = 0; k < 4; ++k) st.gradients.col(g).template segment<Dim>(k * Dim) = ds[k] * r;
  }
  st.projected = projection_ * st.pointwise;
  return st;
}

template <int Dim>
Eigen::VectorXd AxialElement<Dim>::strains(const Coordinates& e) const {
  return evaluate(e).projected;
}

template <int Dim>
double AxialElement<Dim>::energy(const Coordinates& e) const {
  const StrainState st = evaluate(e);
  return 0.5 * axial_stiffness_ * (weight_.array() * st.pointwise.array() * st.projected.array()).sum();
}

template <int Dim>
typename AxialElement<Dim>::Coordinates AxialElement<Dim>::force(const Coordinates& e) const {
  const StrainState st = evaluate(e);
  return axial_stiffness_ * st.gradients * (weight_.array() * st.projected.array()).matrix();
}

template <int Dim>
typename AxialElement<Dim>::Matrix AxialElement<Dim>::tangent(const Coordinates& e) const {
  const StrainState st = evaluate(e);
  const Gradients projected_gradients = st.gradients * projection_.transpose();
  Matrix k = axial_stiffness_ * projected_gradients * weight_.asDiagonal() * st.gradients.transpose();
  Eigen::Matrix4d geometric = Eigen::Matrix4d::Zero();
  for (int g = 0; g < points(); ++g) {
    const Eigen::Vector4d ds(slope_functions_[g].data());
    geometric += axial_stiffness_ * weight_[g] * st.projected[g] * ds * ds.transpose();
  }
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
