#include "lumped/LumpedChainModel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "common/Errors.hpp"
#include "common/Limits.hpp"

namespace helicoseir::lumped {

namespace {

// Validates before any member is built from the input (beads_ is the first member that depends on it).
int checked_beads(const chain::ChainProperties& chain, int beads) {
  chain.validate();
  chain::require_uniform(chain, "the lumped chain");
  if (chain.bending_stiffness != 0.0) {
    throw InputError("bending_stiffness = " + std::to_string(chain.bending_stiffness) +
                     " is out of range for the lumped chain: use 0 (its beads and springs carry no bending)");
  }
  if (beads < 1 || beads > kMaxElements) {
    throw InputError("beads = " + std::to_string(beads) + " is out of range: use 1 to " +
                     std::to_string(kMaxElements));
  }
  return beads;
}

// Index i >= 1 of the sample interval [i - 1, i] that holds s (the end intervals beyond the samples).
std::size_t sample_interval(const std::vector<shooting::ShapeSample>& shape, double s) {
  auto upper = std::lower_bound(shape.begin(), shape.end(), s,
                                [](const shooting::ShapeSample& a, double v) { return a.s < v; });
  if (upper == shape.begin()) ++upper;
  if (upper == shape.end()) --upper;
  return static_cast<std::size_t>(upper - shape.begin());
}

struct CurvePoint {
  double x, y, tension;
};

// The curve at s from the sample above it, along the tangent at the middle of the step (phi linear between
// samples): second order in the sample spacing, with no chord shortcut across a sharp turn.
CurvePoint curve_at(const std::vector<shooting::ShapeSample>& shape, double s) {
  const std::size_t i = sample_interval(shape, s);
  const shooting::ShapeSample& a = shape[i - 1];
  const shooting::ShapeSample& b = shape[i];
  const double xi = std::clamp((s - a.s) / (b.s - a.s), 0.0, 1.0);
  const double phi = a.phi + 0.5 * xi * (b.phi - a.phi);
  const double step = xi * (b.s - a.s);
  return {a.x + step * std::cos(phi), a.y + step * std::sin(phi), (1.0 - xi) * a.tension + xi * b.tension};
}

}  // namespace

template <int Dim>
LumpedChainModel<Dim>::LumpedChainModel(const chain::ChainProperties& p, int beads)
    : chain_(p),
      beads_(checked_beads(p, beads)),
      spring_length_(p.length / beads_),
      spring_stiffness_(p.axial_stiffness / spring_length_),
      bead_mass_(Vector::Constant(beads_, p.density * spring_length_)) {
  bead_mass_[beads_ - 1] *= 0.5;  // the free end carries half a piece
  std::vector<Eigen::Triplet<double>> masses;
  for (int i = 0; i < dof(); ++i) masses.emplace_back(i, i, bead_mass_[i / Dim]);
  mass_.resize(dof(), dof());
  mass_.setFromTriplets(masses.begin(), masses.end());
  build_pattern();
}

// Every spring couples the coordinates of its two beads: a block tridiagonal pattern of Dim x Dim blocks.
template <int Dim>
void LumpedChainModel<Dim>::build_pattern() {
  std::vector<Eigen::Triplet<double>> triplets;
  for (int j = 0; j < beads_; ++j) {
    const int first = std::max(0, j - 1);
    for (int a = first; a <= j; ++a) {
      for (int b = first; b <= j; ++b) {
        for (int r = 0; r < Dim; ++r) {
          for (int c = 0; c < Dim; ++c) triplets.emplace_back(Dim * a + r, Dim * b + c, 0.0);
        }
      }
    }
  }
  pattern_.resize(dof(), dof());
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();
  fill_constant_stiffness();
}

template <int Dim>
int LumpedChainModel<Dim>::value_slot(int row, int col) const {
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  return static_cast<int>(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner);
}

template <int Dim>
void LumpedChainModel<Dim>::fill_constant_stiffness() {
  double* values = pattern_.valuePtr();
  std::fill(values, values + pattern_.nonZeros(), 0.0);
  const double omega2 = chain_.omega * chain_.omega;
  for (int i = 0; i < dof(); ++i) {
    if (i % Dim != 0) values[value_slot(i, i)] = -omega2 * bead_mass_[i / Dim];
  }
}

template <int Dim>
LumpedChainModel<Dim> LumpedChainModel<Dim>::with_omega(double omega) const {
  LumpedChainModel<Dim> turned = *this;
  turned.chain_.omega = omega;
  turned.chain_.validate();
  turned.fill_constant_stiffness();
  return turned;
}

template <int Dim>
LumpedChainModel<Dim> LumpedChainModel<Dim>::with_chain(const chain::ChainProperties& chain) const {
  return LumpedChainModel<Dim>(chain, beads_);
}

template <int Dim>
typename LumpedChainModel<Dim>::Point LumpedChainModel<Dim>::spring_vector(const Vector& q, int j) const {
  const Point lower = q.template segment<Dim>(Dim * j);
  return j == 0 ? lower : Point(lower - q.template segment<Dim>(Dim * (j - 1)));
}

template <int Dim>
double LumpedChainModel<Dim>::tension(double length) const {
  return spring_stiffness_ * (length - spring_length_);
}

// The centrifugal load is linear in q and sits in the pattern (the constant part of the tangent).
template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::static_residual(const Vector& q) const {
  Vector r = pattern_ * q;
  for (int j = 0; j < beads_; ++j) {
    r[Dim * j] -= bead_mass_[j] * chain_.gravity;
    const Point d = spring_vector(q, j);
    const Point force = tension(d.norm()) / d.norm() * d;  // on the lower bead; its opposite on the upper one
    r.template segment<Dim>(Dim * j) += force;
    if (j > 0) r.template segment<Dim>(Dim * (j - 1)) -= force;
  }
  return r;
}

template <int Dim>
void LumpedChainModel<Dim>::tangent_stiffness(const Vector& q, SparseMatrix& out) const {
  if (out.rows() != dof() || out.nonZeros() != pattern_.nonZeros()) {
    out = pattern_;
  } else {
    std::copy(pattern_.valuePtr(), pattern_.valuePtr() + pattern_.nonZeros(), out.valuePtr());
  }
  double* values = out.valuePtr();
  const auto add = [&](int a, int b, const Block& block) {
    for (int c = 0; c < Dim; ++c) {
      for (int r = 0; r < Dim; ++r) values[value_slot(Dim * a + r, Dim * b + c)] += block(r, c);
    }
  };
  for (int j = 0; j < beads_; ++j) {
    // The spring's Hessian in its vector d: EA / h along d, T / |d| across it (the string's geometric
    // stiffness).
    const Point d = spring_vector(q, j);
    const double length = d.norm();
    const Point e = d / length;
    const Block along = e * e.transpose();
    const Block h = spring_stiffness_ * along + tension(length) / length * (Block::Identity() - along);
    add(j, j, h);
    if (j == 0) continue;
    add(j - 1, j - 1, h);
    add(j - 1, j, -h);
    add(j, j - 1, -h);
  }
}

template <int Dim>
typename LumpedChainModel<Dim>::SparseMatrix LumpedChainModel<Dim>::tangent_stiffness(const Vector& q) const {
  SparseMatrix k;
  tangent_stiffness(q, k);
  return k;
}

template <int Dim>
double LumpedChainModel<Dim>::potential_energy(const Vector& q) const {
  double u = 0.5 * q.dot(pattern_ * q);
  for (int j = 0; j < beads_; ++j) {
    const double stretch = spring_vector(q, j).norm() - spring_length_;
    u += 0.5 * spring_stiffness_ * stretch * stretch - bead_mass_[j] * chain_.gravity * q[Dim * j];
  }
  return u;
}

template <int Dim>
typename LumpedChainModel<Dim>::SparseMatrix LumpedChainModel<Dim>::gyroscopic_matrix() const {
  SparseMatrix g(dof(), dof());
  if constexpr (Dim == 3) {
    const double twice_omega = 2.0 * chain_.omega;
    std::vector<Eigen::Triplet<double>> triplets;
    for (int j = 0; j < beads_; ++j) {  // 2 omega m (y, z) -> 2 omega m (-z, y), M J with M diagonal
      triplets.emplace_back(3 * j + 1, 3 * j + 2, -twice_omega * bead_mass_[j]);
      triplets.emplace_back(3 * j + 2, 3 * j + 1, twice_omega * bead_mass_[j]);
    }
    g.setFromTriplets(triplets.begin(), triplets.end());
  }
  return g;
}

template <int Dim>
Eigen::ArrayXd LumpedChainModel<Dim>::position_coordinates() const {
  return Eigen::ArrayXd::Ones(dof());
}

template <int Dim>
std::vector<typename LumpedChainModel<Dim>::Point> LumpedChainModel<Dim>::node_positions(const Vector& q) const {
  std::vector<Point> nodes{Point::Zero()};
  for (int j = 0; j < beads_; ++j) nodes.push_back(q.template segment<Dim>(Dim * j));
  return nodes;
}

template <int Dim>
typename LumpedChainModel<Dim>::Point LumpedChainModel<Dim>::free_end_position(const Vector& q) const {
  return q.template segment<Dim>(Dim * (beads_ - 1));
}

template <int Dim>
std::vector<typename LumpedChainModel<Dim>::Point> LumpedChainModel<Dim>::centerline(const Vector& q,
                                                                                     int points_per_element) const {
  const int per = std::max(1, points_per_element);
  const std::vector<Point> nodes = node_positions(q);
  std::vector<Point> points;
  for (int j = 0; j < beads_; ++j) {
    for (int k = 0; k < per; ++k) {
      const double t = static_cast<double>(k) / per;
      points.push_back((1.0 - t) * nodes[j] + t * nodes[j + 1]);
    }
  }
  points.push_back(nodes.back());
  return points;
}

template <int Dim>
std::vector<double> LumpedChainModel<Dim>::quadrature_tensions(const Vector& q) const {
  std::vector<double> tensions;
  for (int j = 0; j < beads_; ++j) tensions.push_back(tension(spring_vector(q, j).norm()));
  return tensions;
}

template <int Dim>
std::vector<double> LumpedChainModel<Dim>::quadrature_arc_lengths() const {
  std::vector<double> s;
  for (int j = 0; j < beads_; ++j) s.push_back((j + 0.5) * spring_length_);
  return s;
}

template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::beads_on_curve(const shooting::Equilibrium& e,
                                                                             bool prestretch) const {
  const double l = chain_.length;
  const double tension_scale = chain_.density * chain_.gravity * l;
  Vector q = Vector::Zero(dof());
  Point above = Point::Zero(), bead_above = Point::Zero();
  for (int j = 0; j < beads_; ++j) {
    const CurvePoint p = curve_at(e.shape, static_cast<double>(j + 1) / beads_);
    Point on_curve = Point::Zero();
    on_curve[0] = l * p.x;
    on_curve[1] = l * p.y;
    Point chord = on_curve - above;
    if (prestretch) {
      // The spring at its continuum tension: rest length times (1 + T / EA), along the chord.
      const double t = tension_scale * curve_at(e.shape, (j + 0.5) / beads_).tension;
      chord *= spring_length_ * (1.0 + t / chain_.axial_stiffness) / chord.norm();
    }
    bead_above += chord;
    q.template segment<Dim>(Dim * j) = bead_above;
    above = on_curve;
  }
  return q;
}

// The discrete analogue of the continuum's shooting: hung from its free end at radius y_free, each spring
// carries the loads of the beads below it (their weight and centrifugal force) along itself, stretched by
// that tension, which places the bead above it. Every bead is then in equilibrium; the chain is one only
// if it reaches the axis at the top (returned: the top's radius; q translated so that the top is at 0).
template <int Dim>
double LumpedChainModel<Dim>::hang_from_free_end(double y_free, Vector& q) const {
  q = Vector::Zero(dof());
  const double omega2 = chain_.omega * chain_.omega;
  Eigen::Vector2d r(0.0, y_free), carried = Eigen::Vector2d::Zero();
  for (int j = beads_ - 1; j >= 0; --j) {
    q.template segment<2>(Dim * j) = r;
    carried += bead_mass_[j] * Eigen::Vector2d(chain_.gravity, omega2 * r[1]);
    const double t = carried.norm();
    r -= spring_length_ * (1.0 + t / chain_.axial_stiffness) / t * carried;
  }
  // Translated so that the top is at the origin: the springs keep their lengths and directions exactly,
  // and a top radius off the axis changes only the centrifugal loads, by omega^2 m times that radius.
  for (int j = 0; j < beads_; ++j) q.template segment<2>(Dim * j) -= r;
  return r[1];
}

template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::from_equilibrium(const shooting::Equilibrium& e,
                                                                               bool prestretch, Slopes) const {
  const double alpha = chain_.alpha();
  if (std::abs(e.alpha - alpha) > 1e-9 * std::max(1.0, alpha)) {
    std::ostringstream msg;
    msg << "the equilibrium's alpha = " << e.alpha << " does not match the chain's omega^2 l / g = " << alpha;
    throw InputError(msg.str());
  }
  if (e.shape.size() < 2) throw InputError("the equilibrium carries no shape samples (need at least 2)");
  if (!prestretch) return beads_on_curve(e, false);
  // The discrete equilibrium lies O(h^2) from the continuum curve, and a Newton step of that size moves
  // the stiff springs' lengths by its square times EA / h, which the statics' line search refuses: the
  // start is therefore the discrete equilibrium itself, by the secant method on the free-end radius from
  // the continuum's, to the round-off of hanging N beads. A root on the other side of the axis or far
  // inside (the vertical state, y = 0, is a root too) is not this branch's: then, as where the secant
  // fails, the beads on the curve.
  const double l = chain_.length;
  const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * beads_ * l;
  const double continuum = l * e.y_free;
  Vector q;
  double y0 = continuum, y1 = continuum + 1e-6 * l;
  double f0 = hang_from_free_end(y0, q);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f1 = hang_from_free_end(y1, q);
    if (!std::isfinite(f1) || f1 == f0) break;
    if (std::abs(f1) <= tolerance) {
      if (y1 * continuum > 0.0 && std::abs(y1) >= 0.25 * std::abs(continuum)) return q;
      break;
    }
    const double next = y1 - f1 * (y1 - y0) / (f1 - f0);
    y0 = y1;
    f0 = f1;
    y1 = next;
  }
  return beads_on_curve(e, true);
}

template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::vertical_state() const {
  // Spring j carries the weight of the beads below it.
  Vector q = Vector::Zero(dof());
  double weight_below = bead_mass_.sum() * chain_.gravity;
  double x = 0.0;
  for (int j = 0; j < beads_; ++j) {
    x += spring_length_ * (1.0 + weight_below / chain_.axial_stiffness);
    q[Dim * j] = x;
    weight_below -= bead_mass_[j] * chain_.gravity;
  }
  return q;
}

template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::radially_scaled(const Vector& q, double factor) const {
  Vector scaled = q;
  for (int i = 0; i < dof(); ++i) {
    if (i % Dim != 0) scaled[i] *= factor;
  }
  return scaled;
}

template <int Dim>
typename LumpedChainModel<Dim>::Vector LumpedChainModel<Dim>::rotation_generator(const Vector& q) const {
  Vector g = Vector::Zero(dof());
  if constexpr (Dim == 3) {
    for (int j = 0; j < beads_; ++j) {
      g[3 * j + 1] = -q[3 * j + 2];
      g[3 * j + 2] = q[3 * j + 1];
    }
  }
  return g;
}

template class LumpedChainModel<2>;
template class LumpedChainModel<3>;

}  // namespace helicoseir::lumped
