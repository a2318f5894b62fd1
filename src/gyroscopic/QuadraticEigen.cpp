#include "gyroscopic/QuadraticEigen.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace helicoseir::gyroscopic {

namespace {

using Complex = std::complex<double>;

int sign(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

// Undamped without G: lambda^2 = -mu for each diagonal stiffness mu; an oscillation's energy is 2 mu > 0.
Eigenpairs stiffness_only(const ReducedSystem& s, bool vectors) {
  Eigenpairs out;
  // Each mode is its own eigenvector; the symmetry's share is zero, since h = W^T G g_hat vanishes with G.
  if (vectors) out.vectors = Eigen::MatrixXcd::Zero(s.size() + (s.symmetry_removed ? 1 : 0), 2 * s.size());
  for (double mu : s.stiffness) {
    if (vectors) {
      const Eigen::Index mode = static_cast<Eigen::Index>(out.values.size()) / 2;
      out.vectors(mode, 2 * mode) = out.vectors(mode, 2 * mode + 1) = 1.0;
    }
    const double root = std::sqrt(std::abs(mu));
    const bool oscillation = mu >= 0.0;
    for (double side : {1.0, -1.0}) {
      out.values.push_back(oscillation ? Complex(0.0, side * root) : Complex(side * root, 0.0));
      out.krein.push_back(oscillation ? 1 : 0);
    }
  }
  out.converged = true;
  return out;
}

// Kh + h h^T: the stiffness at fixed angular momentum (ReducedSystem.hpp).
Eigen::MatrixXd amended_stiffness(const ReducedSystem& s) {
  Eigen::MatrixXd k = s.coupled_stiffness;
  if (s.symmetry_removed) k += s.coupling * s.coupling.transpose();
  return k;
}

// sqrt|K_ii|, at least 1: the modal displacements in units of their own frequency.
Eigen::VectorXd displacement_scale(const Eigen::MatrixXd& k) {
  return k.diagonal().cwiseAbs().cwiseMax(1.0).cwiseSqrt();
}

// The companion of y'' + G y' + K y = 0 for (d y, y'), d = displacement_scale(K).
Eigen::MatrixXd undamped_companion(const Eigen::MatrixXd& k, const Eigen::MatrixXd& g, const Eigen::VectorXd& d) {
  const Eigen::Index m = k.rows();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  a.topRightCorner(m, m) = d.asDiagonal();
  a.bottomLeftCorner(m, m) = -k * d.cwiseInverse().asDiagonal();
  a.bottomRightCorner(m, m) = -g;
  return a;
}

// The companion of (d y, y', b) of the damped system (ReducedSystem.hpp); b only when a symmetry is removed.
Eigen::MatrixXd damped_companion(const ReducedSystem& s, double gamma) {
  const Eigen::Index m = s.size();
  const Eigen::Index extra = s.symmetry_removed ? 1 : 0;
  const Eigen::MatrixXd& k = s.coupled_stiffness;
  const Eigen::VectorXd d = displacement_scale(k);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * m + extra, 2 * m + extra);
  a.block(0, m, m, m) = d.asDiagonal();
  a.block(m, 0, m, m) = -k * d.cwiseInverse().asDiagonal();
  a.block(m, m, m, m) = -s.gyroscopic - gamma * Eigen::MatrixXd::Identity(m, m);
  if (extra == 1) {
    a.block(m, 2 * m, m, 1) = -s.coupling;
    a.block(2 * m, m, 1, m) = s.coupling.transpose();
    a(2 * m, 2 * m) = -gamma;
  }
  return a;
}

// Each eigenvalue paired with the computed one nearest to its reflection -conj(lambda) (see the header).
std::vector<Complex> hamiltonian_symmetrized(const Eigen::VectorXcd& l) {
  std::vector<Complex> out(static_cast<std::size_t>(l.size()));
  for (Eigen::Index j = 0; j < l.size(); ++j) {
    Eigen::Index nearest = 0;
    (l.array() + std::conj(l[j])).abs().minCoeff(&nearest);
    out[static_cast<std::size_t>(j)] =
        nearest == j ? Complex(0.0, l[j].imag()) : 0.5 * (l[j] - std::conj(l[nearest]));
  }
  return out;
}

// The reduced eigenvectors (y; a) from the companion's (d y, y', ...): the symmetry's share a from b = lambda a,
// with b the third block of the damped companion or, undamped, h^T y (zero angular momentum, see
// ReducedSystem.hpp). A zero eigenvalue (only at a bifurcation point) has no share.
Eigen::MatrixXcd reduced_vectors(const ReducedSystem& s, const Eigen::MatrixXcd& companion_vectors,
                                 const Eigen::VectorXcd& values, const Eigen::VectorXd& d, bool damped_form) {
  const Eigen::Index m = s.size();
  const Eigen::Index extra = s.symmetry_removed ? 1 : 0;
  Eigen::MatrixXcd out(m + extra, values.size());
  out.topRows(m) = d.cwiseInverse().asDiagonal() * companion_vectors.topRows(m);
  if (extra == 0) return out;
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    const Complex b = damped_form ? companion_vectors(2 * m, j) : Complex(s.coupling.dot(out.col(j).head(m)));
    out(m, j) = values[j] == 0.0 ? Complex(0.0) : b / values[j];
  }
  return out;
}

Eigenpairs gyroscopic(const ReducedSystem& s, bool vectors) {
  const Eigen::MatrixXd k = amended_stiffness(s);
  const Eigen::VectorXd d = displacement_scale(k);
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(undamped_companion(k, s.gyroscopic, d));
  Eigenpairs out;
  if (eigen.info() != Eigen::Success) return out;
  out.values = hamiltonian_symmetrized(eigen.eigenvalues());
  const Eigen::Index m = s.size();
  for (std::size_t j = 0; j < out.values.size(); ++j) {
    if (out.values[j].real() != 0.0) {
      out.krein.push_back(0);
      continue;
    }
    const Eigen::VectorXcd y = d.cwiseInverse().asDiagonal() * eigen.eigenvectors().col(static_cast<Eigen::Index>(j)).head(m);
    const double w = out.values[j].imag();
    out.krein.push_back(sign((y.adjoint() * k * y).real()(0) + w * w * y.squaredNorm()));
  }
  if (vectors) out.vectors = reduced_vectors(s, eigen.eigenvectors(), eigen.eigenvalues(), d, false);
  out.converged = true;
  return out;
}

Eigenpairs damped(const ReducedSystem& s, double gamma, bool vectors) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(damped_companion(s, gamma), vectors);
  Eigenpairs out;
  if (eigen.info() != Eigen::Success) return out;
  const Eigen::VectorXcd l = eigen.eigenvalues();
  out.values.assign(l.data(), l.data() + l.size());
  out.krein.assign(out.values.size(), 0);
  if (vectors) out.vectors = reduced_vectors(s, eigen.eigenvectors(), l, displacement_scale(s.coupled_stiffness), true);
  out.converged = true;
  return out;
}

}  // namespace

Eigenpairs quadratic_eigenvalues(const ReducedSystem& system, double gamma, bool vectors) {
  if (gamma > 0.0) return damped(system, gamma, vectors);
  return system.gyroscopic.isZero(0.0) ? stiffness_only(system, vectors) : gyroscopic(system, vectors);
}

}  // namespace helicoseir::gyroscopic
