#include "ancf/CableModel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "ancf/CableElement.hpp"
#include "common/Errors.hpp"
#include "common/Limits.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::ancf {

namespace {
// Validates before any member is built from the input (elements_ is the first member that depends on it).
int checked_elements(const chain::ChainProperties& chain, int elements) {
  chain.validate();
  chain::require_uniform(chain, "the ANCF cable");
  if (elements < 1 || elements > kMaxElements) {
    throw InputError("elements = " + std::to_string(elements) + " is out of range: use 1 to " +
                     std::to_string(kMaxElements));
  }
  return elements;
}
}  // namespace

template <int Dim>
CableModel<Dim>::CableModel(const chain::ChainProperties& p, int elements, Discretization d)
    : chain_(p),
      discretization_(d),
      elements_(checked_elements(p, elements)),
      dof_((elements_ + 1) * kNodeCoordinates - Dim),
      element_length_(p.length / elements_),
      axial_(p.axial_stiffness, element_length_, d) {
  gravity_load_ = Vector::Zero(dof_);
  const Eigen::Vector4d load = hermite_load(p.density * p.gravity, element_length_);
  for (int j = 0; j < elements_; ++j) {
    for (int k = 0; k < 4; ++k) {
      const int i = free_index(j, k * Dim);  // the axial (x, along g) component of block k
      if (i >= 0) gravity_load_[i] += load[k];
    }
  }
  build_mass();
  build_stiffness_pattern();
}

template <int Dim>
int CableModel<Dim>::free_index(int element, int local) const {
  return element * kNodeCoordinates + local - Dim;
}

template <int Dim>
typename CableModel<Dim>::ElementVector CableModel<Dim>::gather(const Vector& q, int element) const {
  ElementVector e;
  for (int a = 0; a < kElementCoordinates; ++a) {
    const int i = free_index(element, a);
    e[a] = i < 0 ? 0.0 : q[i];  // the top position is the origin
  }
  return e;
}

template <int Dim>
void CableModel<Dim>::build_mass() {
  const Eigen::Matrix4d m = hermite_mass(chain_.density, element_length_);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int j = 0; j < elements_; ++j) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        for (int c = 0; c < Dim; ++c) {
          const int row = free_index(j, a * Dim + c);
          const int col = free_index(j, b * Dim + c);
          if (row >= 0 && col >= 0) triplets.emplace_back(row, col, m(a, b));
        }
      }
    }
  }
  mass_.resize(dof_, dof_);
  mass_.setFromTriplets(triplets.begin(), triplets.end());
}

// The pattern holds the configuration-independent part of the tangent, EI K_b - omega^2 M P_radial,
// with explicit entries for every element coupling, so that the axial part can be added in place.
template <int Dim>
void CableModel<Dim>::build_stiffness_pattern() {
  std::vector<Eigen::Triplet<double>> triplets;
  for (int j = 0; j < elements_; ++j) {
    for (int a = 0; a < kElementCoordinates; ++a) {
      for (int b = 0; b < kElementCoordinates; ++b) {
        const int row = free_index(j, a);
        const int col = free_index(j, b);
        if (row >= 0 && col >= 0) triplets.emplace_back(row, col, 0.0);
      }
    }
  }
  stiffness_pattern_.resize(dof_, dof_);
  stiffness_pattern_.setFromTriplets(triplets.begin(), triplets.end());
  stiffness_pattern_.makeCompressed();
  value_slots_.assign(static_cast<std::size_t>(elements_) * kElementCoordinates * kElementCoordinates, -1);
  const int* outer = stiffness_pattern_.outerIndexPtr();
  const int* inner = stiffness_pattern_.innerIndexPtr();
  for (int j = 0; j < elements_; ++j) {
    for (int a = 0; a < kElementCoordinates; ++a) {
      for (int b = 0; b < kElementCoordinates; ++b) {
        const int row = free_index(j, a);
        const int col = free_index(j, b);
        if (row < 0 || col < 0) continue;
        const int* hit = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
        value_slots_[(static_cast<std::size_t>(j) * kElementCoordinates + a) * kElementCoordinates + b] =
            static_cast<int>(hit - inner);
      }
    }
  }
  fill_constant_stiffness();
}

template <int Dim>
void CableModel<Dim>::fill_constant_stiffness() {
  const Eigen::Matrix4d m = hermite_mass(chain_.density, element_length_);
  const Eigen::Matrix4d kb = chain_.bending_stiffness * hermite_bending(element_length_);
  const double omega2 = chain_.omega * chain_.omega;
  double* values = stiffness_pattern_.valuePtr();
  std::fill(values, values + stiffness_pattern_.nonZeros(), 0.0);
  for (int j = 0; j < elements_; ++j) {
    const int* slots = &value_slots_[static_cast<std::size_t>(j) * kElementCoordinates * kElementCoordinates];
    for (int a = 0; a < kElementCoordinates; ++a) {
      for (int b = 0; b < kElementCoordinates; ++b) {
        const int slot = slots[a * kElementCoordinates + b];
        const int ca = a % Dim;
        if (slot < 0 || ca != b % Dim) continue;
        values[slot] += kb(a / Dim, b / Dim) - (ca > 0 ? omega2 * m(a / Dim, b / Dim) : 0.0);
      }
    }
  }
}

template <int Dim>
CableModel<Dim> CableModel<Dim>::with_omega(double omega) const {
  CableModel<Dim> turned = *this;
  turned.chain_.omega = omega;
  turned.chain_.validate();
  turned.fill_constant_stiffness();
  return turned;
}

template <int Dim>
CableModel<Dim> CableModel<Dim>::with_chain(const chain::ChainProperties& chain) const {
  return CableModel<Dim>(chain, elements_, discretization_);
}

template <int Dim>
typename CableModel<Dim>::Vector CableModel<Dim>::static_residual(const Vector& q) const {
  // The constant part of the tangent is exactly the linear part of the residual.
  Vector r = stiffness_pattern_ * q - gravity_load_;
  for (int j = 0; j < elements_; ++j) {
    const ElementVector f = axial_.force(gather(q, j));
    for (int a = 0; a < kElementCoordinates; ++a) {
      const int i = free_index(j, a);
      if (i >= 0) r[i] += f[a];
    }
  }
  return r;
}

template <int Dim>
void CableModel<Dim>::tangent_stiffness(const Vector& q, SparseMatrix& out) const {
  if (out.rows() != dof_ || out.nonZeros() != stiffness_pattern_.nonZeros()) {
    out = stiffness_pattern_;
  } else {
    std::copy(stiffness_pattern_.valuePtr(), stiffness_pattern_.valuePtr() + stiffness_pattern_.nonZeros(),
              out.valuePtr());
  }
  double* values = out.valuePtr();
  for (int j = 0; j < elements_; ++j) {
    const ElementMatrix k = axial_.tangent(gather(q, j));
    const int* slots = &value_slots_[static_cast<std::size_t>(j) * kElementCoordinates * kElementCoordinates];
    for (int a = 0; a < kElementCoordinates; ++a) {
      for (int b = 0; b < kElementCoordinates; ++b) {
        const int slot = slots[a * kElementCoordinates + b];
        if (slot >= 0) values[slot] += k(a, b);
      }
    }
  }
}

template <int Dim>
typename CableModel<Dim>::SparseMatrix CableModel<Dim>::tangent_stiffness(const Vector& q) const {
  SparseMatrix k;
  tangent_stiffness(q, k);
  return k;
}

template <int Dim>
double CableModel<Dim>::potential_energy(const Vector& q) const {
  double u = 0.5 * q.dot(stiffness_pattern_ * q) - gravity_load_.dot(q);
  for (int j = 0; j < elements_; ++j) u += axial_.energy(gather(q, j));
  return u;
}

namespace {
// Cubic Hermite interpolation of the shooting shape in s, with the unit tangent as the derivative.
struct CurvePoint {
  double x, y, dx, dy, tension;
};

// Index i >= 1 of the sample interval [i - 1, i] that holds s.
std::size_t sample_interval(const std::vector<shooting::ShapeSample>& shape, double s) {
  auto upper = std::lower_bound(shape.begin(), shape.end(), s,
                                [](const shooting::ShapeSample& a, double v) { return a.s < v; });
  if (upper == shape.begin()) ++upper;
  if (upper == shape.end()) --upper;
  return static_cast<std::size_t>(upper - shape.begin());
}

CurvePoint curve_at(const std::vector<shooting::ShapeSample>& shape, double s) {
  const auto upper = shape.begin() + static_cast<std::ptrdiff_t>(sample_interval(shape, s));
  const auto& a = *(upper - 1);
  const auto& b = *upper;
  const double h = b.s - a.s;
  const double xi = std::clamp((s - a.s) / h, 0.0, 1.0);
  const auto n = hermite_values(xi, h);
  const auto dn = hermite_slopes(xi, h);
  const double ax = std::cos(a.phi), ay = std::sin(a.phi), bx = std::cos(b.phi), by = std::sin(b.phi);
  CurvePoint p;
  p.x = n[0] * a.x + n[1] * ax + n[2] * b.x + n[3] * bx;
  p.y = n[0] * a.y + n[1] * ay + n[2] * b.y + n[3] * by;
  p.dx = dn[0] * a.x + dn[1] * ax + dn[2] * b.x + dn[3] * bx;
  p.dy = dn[0] * a.y + dn[1] * ay + dn[2] * b.y + dn[3] * by;
  p.tension = (1.0 - xi) * a.tension + xi * b.tension;
  return p;
}

// Slopes of length 4 tan(theta / 4) / theta, the handle of the cubic closest to a circular arc of turning
// angle theta, with theta the turn of the continuum's tangent over each element (a node takes the mean over
// its elements).
double arc_slope_magnitude(const std::vector<shooting::ShapeSample>& shape, int node, int elements) {
  const auto tangent_at = [&](int k) {
    const CurvePoint p = curve_at(shape, static_cast<double>(k) / elements);
    return std::array<double, 2>{p.dx, p.dy};
  };
  const auto magnitude = [&](int k) {
    const auto a = tangent_at(k), b = tangent_at(k + 1);
    const double theta = std::abs(std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]));
    return theta < 1e-4 ? 1.0 + theta * theta / 48.0 : 4.0 * std::tan(theta / 4.0) / theta;
  };
  if (node == 0) return magnitude(0);
  if (node == elements) return magnitude(elements - 1);
  return 0.5 * (magnitude(node - 1) + magnitude(node));
}
}  // namespace

template <int Dim>
typename CableModel<Dim>::Vector CableModel<Dim>::from_equilibrium(const shooting::Equilibrium& e,
                                                                   bool prestretch, Slopes slopes) const {
  const double alpha = chain_.alpha();
  if (std::abs(e.alpha - alpha) > 1e-9 * std::max(1.0, alpha)) {
    std::ostringstream msg;
    msg << "the equilibrium's alpha = " << e.alpha << " does not match the cable's omega^2 l / g = " << alpha;
    throw InputError(msg.str());
  }
  if (e.shape.size() < 2) throw InputError("the equilibrium carries no shape samples (need at least 2)");
  const double l = chain_.length;
  const double strain_per_tension = prestretch ? chain_.density * chain_.gravity * l /
                                                     chain_.axial_stiffness : 0.0;
  // The stretched curve r(s) = integral (1 + e(s)) t(s) ds with the Green strain e = T / EA: the
  // inextensible shape plus the displacement D(s) = integral (|r'| - 1) t ds, accumulated by the trapezoidal
  // rule on the samples. Positions and slopes must agree, or EA turns the mismatch into large forces.
  std::vector<std::array<double, 2>> displacement(e.shape.size(), {0.0, 0.0});
  auto excess = [&](const shooting::ShapeSample& a) {
    return std::sqrt(1.0 + 2.0 * strain_per_tension * a.tension) - 1.0;
  };
  for (std::size_t i = 1; i < e.shape.size(); ++i) {
    const auto& a = e.shape[i - 1];
    const auto& b = e.shape[i];
    const double ds = l * (b.s - a.s);
    displacement[i][0] = displacement[i - 1][0] + 0.5 * ds * (excess(a) * std::cos(a.phi) + excess(b) * std::cos(b.phi));
    displacement[i][1] = displacement[i - 1][1] + 0.5 * ds * (excess(a) * std::sin(a.phi) + excess(b) * std::sin(b.phi));
  }
  Vector q(dof_);
  for (int node = 0; node <= elements_; ++node) {
    const double s = static_cast<double>(node) / elements_;
    const CurvePoint p = curve_at(e.shape, s);
    const std::size_t upper = sample_interval(e.shape, s);
    const double xi = std::clamp((s - e.shape[upper - 1].s) / (e.shape[upper].s - e.shape[upper - 1].s), 0.0, 1.0);
    const double stretch = std::sqrt(1.0 + 2.0 * strain_per_tension * p.tension);
    const double norm = std::hypot(p.dx, p.dy);
    Eigen::Matrix<double, kNodeCoordinates, 1> nodal = Eigen::Matrix<double, kNodeCoordinates, 1>::Zero();
    for (int c = 0; c < 2; ++c) {
      const double shift = (1.0 - xi) * displacement[upper - 1][c] + xi * displacement[upper][c];
      nodal[c] = l * (c == 0 ? p.x : p.y) + shift;
    }
    const double magnitude = slopes == Slopes::Arc ? stretch * arc_slope_magnitude(e.shape, node, elements_) : stretch;
    nodal[Dim] = magnitude * p.dx / norm;
    nodal[Dim + 1] = magnitude * p.dy / norm;
    for (int c = 0; c < kNodeCoordinates; ++c) {
      const int i = node * kNodeCoordinates + c - Dim;
      if (i >= 0) q[i] = nodal[c];
    }
  }
  return q;
}

template <int Dim>
typename CableModel<Dim>::Vector CableModel<Dim>::vertical_state() const {
  return from_equilibrium(shooting::ContinuumReference(chain_).vertical_state(chain_.alpha()), true);
}

template <int Dim>
typename CableModel<Dim>::Vector CableModel<Dim>::radially_scaled(const Vector& q, double factor) const {
  // The free coordinates are the top slope, then position and slope of each node: Dim components each,
  // the axial (x) one first.
  Vector scaled = q;
  for (int i = 0; i < dof_; ++i) {
    if (i % Dim != 0) scaled[i] *= factor;
  }
  return scaled;
}

template <int Dim>
typename CableModel<Dim>::Vector CableModel<Dim>::rotation_generator(const Vector& q) const {
  Vector g = Vector::Zero(dof_);
  if constexpr (Dim == 3) {
    // Blocks of three (x, y, z), the top slope first: the free coordinates start at a block boundary.
    for (int i = 0; i < dof_; i += 3) {
      g[i + 1] = -q[i + 2];
      g[i + 2] = q[i + 1];
    }
  }
  return g;
}

template <int Dim>
typename CableModel<Dim>::SparseMatrix CableModel<Dim>::gyroscopic_matrix() const {
  SparseMatrix j(dof_, dof_);
  if constexpr (Dim == 3) {
    std::vector<Eigen::Triplet<double>> triplets;
    for (int i = 0; i < dof_; i += 3) {  // (y, z) -> (-z, y), as rotation_generator
      triplets.emplace_back(i + 1, i + 2, -1.0);
      triplets.emplace_back(i + 2, i + 1, 1.0);
    }
    j.setFromTriplets(triplets.begin(), triplets.end());
  }
  return SparseMatrix(2.0 * chain_.omega * (mass_ * j));
}

template <int Dim>
Eigen::ArrayXd CableModel<Dim>::position_coordinates() const {
  // Free coordinate i is component (i + Dim) mod 2 Dim of its node's {r, r'}: the top position is fixed.
  Eigen::ArrayXd w(dof_);
  for (int i = 0; i < dof_; ++i) w[i] = (i + Dim) % kNodeCoordinates < Dim ? 1.0 : 0.0;
  return w;
}

template <int Dim>
std::vector<typename CableModel<Dim>::Point> CableModel<Dim>::node_positions(const Vector& q) const {
  // Node k's position is local coordinate 0 of element k (for the free end, of the element after the last).
  std::vector<Point> nodes{Point::Zero()};
  for (int node = 1; node <= elements_; ++node) nodes.push_back(q.template segment<Dim>(free_index(node, 0)));
  return nodes;
}

template <int Dim>
typename CableModel<Dim>::Point CableModel<Dim>::free_end_position(const Vector& q) const {
  return q.template segment<Dim>(dof_ - kNodeCoordinates);
}

template <int Dim>
std::vector<typename CableModel<Dim>::Point> CableModel<Dim>::centerline(const Vector& q,
                                                                         int points_per_element) const {
  std::vector<Point> points;
  const int per = std::max(1, points_per_element);
  for (int j = 0; j < elements_; ++j) {
    const ElementVector e = gather(q, j);
    for (int k = 0; k < per; ++k) {
      const auto n = hermite_values(static_cast<double>(k) / per, element_length_);
      Point r = Point::Zero();
      for (int b = 0; b < 4; ++b) r += n[b] * e.template segment<Dim>(b * Dim);
      points.push_back(r);
    }
  }
  points.push_back(free_end_position(q));
  return points;
}

template <int Dim>
std::vector<double> CableModel<Dim>::quadrature_tensions(const Vector& q) const {
  std::vector<double> tensions;
  for (int j = 0; j < elements_; ++j) {
    const Eigen::VectorXd eps = axial_.strains(gather(q, j));
    for (double strain : eps) tensions.push_back(chain_.axial_stiffness * strain);
  }
  return tensions;
}

template <int Dim>
std::vector<double> CableModel<Dim>::quadrature_arc_lengths() const {
  const QuadratureRule rule = gauss_legendre(discretization_.axial_quadrature_points);
  std::vector<double> s;
  for (int j = 0; j < elements_; ++j) {
    for (double xi : rule.xi) s.push_back((j + xi) * element_length_);
  }
  return s;
}

template class CableModel<2>;
template class CableModel<3>;

}  // namespace helicoseir::ancf
