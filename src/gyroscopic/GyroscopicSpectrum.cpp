#include "gyroscopic/GyroscopicSpectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ancf/CableModel.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "gyroscopic/QuadraticEigen.hpp"
#include "gyroscopic/ReducedSystem.hpp"
#include "lumped/LumpedChainModel.hpp"

namespace helicoseir::gyroscopic {

namespace {

using Complex = std::complex<double>;

// A planar state's z are zero; the statics keep them exactly zero from a planar start.
constexpr double kPlanarTolerance = 1e-12;

GyroscopicSpectrum failed(Failure why, std::string detail) {
  GyroscopicSpectrum out;
  out.failure = why;
  out.detail = std::move(detail);
  return out;
}

void take_stiffness(const ReducedSystem& r, GyroscopicSpectrum& out) {
  const auto values = [&](Eigen::Index first, Eigen::Index count) {
    std::vector<double> v(r.stiffness.data() + first, r.stiffness.data() + first + count);
    std::sort(v.begin(), v.end());
    return v;
  };
  out.in_plane_stiffness = values(0, r.in_plane_size);
  out.out_of_plane_stiffness = values(r.in_plane_size, r.size() - r.in_plane_size);
  const auto negative = [](const std::vector<double>& v) {
    return static_cast<int>(std::count_if(v.begin(), v.end(), [](double mu) { return mu < 0.0; }));
  };
  out.negative_in_plane = negative(out.in_plane_stiffness);
  out.negative_out_of_plane = negative(out.out_of_plane_stiffness);
  out.basis_size = r.size();
  out.symmetry_removed = r.symmetry_removed;
  out.symmetry_residual = r.symmetry_residual;
}

// Growth, verdict and the count over the whole spectrum; the most unstable eigenvalue decides the verdict.
void take_stability(const Eigenpairs& e, GyroscopicSpectrum& out) {
  const auto most = std::max_element(e.values.begin(), e.values.end(),
                                     [](Complex a, Complex b) { return a.real() < b.real(); });
  out.max_real_part = most->real();
  out.unstable_count = static_cast<int>(
      std::count_if(e.values.begin(), e.values.end(), [](Complex l) { return l.real() > 0.0; }));
  if (most->real() <= 0.0) return;
  out.verdict = most->imag() == 0.0 ? Verdict::Divergence : Verdict::Flutter;
  out.growth_rate = most->real();
  out.frequency = std::abs(most->imag());
}

// The reduced eigenvector (y; a) as x = W y + a g_hat, scaled to x^H M x = 1 with its largest component
// real positive: a normalization that does not depend on the eigen-solver's arbitrary phase.
Eigen::VectorXcd full_vector(const ReducedSystem& r, const Eigen::SparseMatrix<double>& mass,
                             const Eigen::VectorXcd& reduced) {
  Eigen::VectorXcd x = r.basis * reduced.head(r.size());
  if (r.symmetry_removed) x += reduced[r.size()] * r.symmetry_direction;
  Eigen::Index largest = 0;
  x.cwiseAbs().maxCoeff(&largest);
  const Complex phase = std::abs(x[largest]) > 0.0 ? std::conj(x[largest]) / std::abs(x[largest]) : Complex(1.0);
  const double norm = std::sqrt(x.dot(mass * x).real());
  x *= phase / norm;
  x[largest] = std::abs(x[largest]);  // real to the last bit, not to the round-off of the product
  return x;
}

// One of each conjugate pair, by modulus; the first `count`, and further ones while any unstable is left.
std::vector<std::complex<double>> listed_values(const Eigenpairs& e, int count) {
  std::vector<Complex> upper;
  for (Complex l : e.values) {
    if (l.imag() >= 0.0) upper.push_back(l);
  }
  std::sort(upper.begin(), upper.end(), [](Complex x, Complex y) {
    if (std::abs(x) != std::abs(y)) return std::abs(x) < std::abs(y);
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  std::size_t listed = std::min(upper.size(), static_cast<std::size_t>(count));
  for (std::size_t k = listed; k < upper.size(); ++k) {
    if (upper[k].real() > 0.0) listed = k + 1;
  }
  upper.resize(listed);
  return upper;
}

// The listed eigenvalues with their Krein signs and, when asked, their eigenvectors in full coordinates.
void take_listing(const ReducedSystem& r, const Linearization& linearization, const Eigenpairs& e,
                  const GyroscopicOptions& options, GyroscopicSpectrum& out) {
  out.eigenvalues = listed_values(e, options.eigenvalues);
  if (options.eigenvectors) out.eigenvectors.resize(linearization.mass.rows(), static_cast<Eigen::Index>(out.eigenvalues.size()));
  for (std::size_t k = 0; k < out.eigenvalues.size(); ++k) {
    const Eigen::VectorXcd reduced = reduced_eigenvector(r, options.damping, out.eigenvalues[k]);
    out.krein.push_back(krein_signature(r, options.damping, out.eigenvalues[k], reduced));
    if (options.eigenvectors) out.eigenvectors.col(static_cast<Eigen::Index>(k)) = full_vector(r, linearization.mass, reduced);
  }
}

GyroscopicSpectrum spectrum_of(const Linearization& linearization, const GyroscopicOptions& options) {
  BasisOptions basis;
  basis.basis = options.method == Method::Dense ? Basis::Complete : Basis::LowestModes;
  basis.modes = options.basis_modes;
  basis.eigen_solver = options.eigen_solver;
  const ReducedSystem reduced = reduce(linearization, basis);
  if (!reduced.converged) return failed(Failure::StiffnessModes, reduced.failure);
  const Eigenpairs pairs = quadratic_eigenvalues(reduced, options.damping);
  if (!pairs.converged) return failed(Failure::QuadraticSpectrum, "the dense eigen-solver of the reduced problem did not converge");
  GyroscopicSpectrum out;
  out.status = Status::Converged;
  take_stiffness(reduced, out);
  take_stability(pairs, out);
  take_listing(reduced, linearization, pairs, options, out);
  return out;
}

}  // namespace

void GyroscopicOptions::validate() const {
  if (!std::isfinite(damping) || damping < 0.0) {
    throw InputError("damping = " + format_number(damping) + " is out of range: use a finite gamma >= 0");
  }
  if (basis_modes < 1 || eigenvalues < 1) {
    throw InputError("basis_modes and eigenvalues must be at least 1 (got " + std::to_string(basis_modes) + " and " +
                     std::to_string(eigenvalues) + ")");
  }
}

template <ancf::DiscreteChainModel Model>
GyroscopicSpectrum gyroscopic_spectrum(const Model& model, const Eigen::VectorXd& q, const GyroscopicOptions& options) {
  static_assert(Model::kDimension == 3, "the gyroscopic spectrum is that of the chain in space");
  options.validate();
  if (q.size() != model.dof()) {
    throw InputError("the state has " + std::to_string(q.size()) + " coordinates, the model " +
                     std::to_string(model.dof()));
  }
  if (out_of_plane_extent(q) > kPlanarTolerance) {
    return failed(Failure::NotPlanar, "the state leaves the plane z = 0 (largest |z| / |q| = " +
                                          format_number(out_of_plane_extent(q), 3) + ")");
  }
  Linearization linearization{model.tangent_stiffness(q), model.mass(), model.gyroscopic_matrix(),
                              model.rotation_generator(q), model.chain().omega};
  if (!options.coriolis) linearization.gyroscopic.setZero();
  return spectrum_of(linearization, options);
}

template GyroscopicSpectrum gyroscopic_spectrum(const ancf::CableModel<3>&, const Eigen::VectorXd&,
                                                const GyroscopicOptions&);
template GyroscopicSpectrum gyroscopic_spectrum(const lumped::LumpedChainModel<3>&, const Eigen::VectorXd&,
                                                const GyroscopicOptions&);

}  // namespace helicoseir::gyroscopic
