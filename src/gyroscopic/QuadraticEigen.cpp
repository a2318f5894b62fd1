#include "gyroscopic/QuadraticEigen.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace helicoseir::gyroscopic {

namespace {

using Complex = std::complex<double>;

int sign(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

// Undamped without G: lambda^2 = -mu for each diagonal stiffness mu.
Eigenpairs stiffness_only(const ReducedSystem& s) {
  Eigenpairs out;
  for (double mu : s.stiffness) {
    const double root = std::sqrt(std::abs(mu));
    for (double side : {1.0, -1.0}) out.values.push_back(mu >= 0.0 ? Complex(0.0, side * root) : Complex(side * root, 0.0));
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
Eigen::MatrixXd undamped_companion(const Eigen::MatrixXd& k, const Eigen::MatrixXd& g) {
  const Eigen::VectorXd d = displacement_scale(k);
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
    (l.array() + std::conj(l[j])).abs2().minCoeff(&nearest);
    out[static_cast<std::size_t>(j)] =
        nearest == j ? Complex(0.0, l[j].imag()) : 0.5 * (l[j] - std::conj(l[nearest]));
  }
  return out;
}

Eigenpairs gyroscopic(const ReducedSystem& s) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(undamped_companion(amended_stiffness(s), s.gyroscopic), false);
  Eigenpairs out;
  if (eigen.info() != Eigen::Success) return out;
  out.values = hamiltonian_symmetrized(eigen.eigenvalues());
  out.converged = true;
  return out;
}

Eigenpairs damped(const ReducedSystem& s, double gamma) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(damped_companion(s, gamma), false);
  Eigenpairs out;
  if (eigen.info() != Eigen::Success) return out;
  const Eigen::VectorXcd l = eigen.eigenvalues();
  out.values.assign(l.data(), l.data() + l.size());
  out.converged = true;
  return out;
}

// P(lambda) = lambda^2 I + lambda (Gh + gamma I) + Kh + lambda / (lambda + gamma) h h^T: the system on y
// alone once b = lambda h^T y / (lambda + gamma) is eliminated (undamped: Kh + h h^T, the amended stiffness).
Eigen::MatrixXcd reduced_pencil(const ReducedSystem& s, double gamma, Complex lambda) {
  const Eigen::Index m = s.size();
  Eigen::MatrixXcd p = lambda * (s.gyroscopic.cast<Complex>() + gamma * Eigen::MatrixXcd::Identity(m, m));
  p += s.coupled_stiffness.cast<Complex>();
  p.diagonal().array() += lambda * lambda;
  if (s.symmetry_removed) {
    p += (lambda / (lambda + gamma)) * (s.coupling * s.coupling.transpose()).cast<Complex>();
  }
  return p;
}

}  // namespace

Eigenpairs quadratic_eigenvalues(const ReducedSystem& system, double gamma) {
  if (gamma > 0.0) return damped(system, gamma);
  return system.gyroscopic.isZero(0.0) ? stiffness_only(system) : gyroscopic(system);
}

Eigen::VectorXcd reduced_eigenvector(const ReducedSystem& system, double gamma, Complex lambda) {
  const Eigen::Index m = system.size();
  // Inverse iteration: P is singular at an eigenvalue only to round-off, and the solve's growth in the
  // null direction is what is wanted. The shift is moved off lambda by far less than any gap between
  // eigenvalues, so that an eigenvalue computed to the last bit cannot make the factorization break down.
  const Complex shift = lambda + 1e-12 * std::max(1.0, std::abs(lambda));
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(reduced_pencil(system, gamma, shift));
  Eigen::VectorXcd y = Eigen::VectorXcd::LinSpaced(m, 1.0, 2.0);  // deterministic, not orthogonal to a mode
  for (int step = 0; step < 3; ++step) {
    y = lu.solve(y);
    y /= y.norm();
  }
  Eigen::VectorXcd out(m + (system.symmetry_removed ? 1 : 0));
  out.head(m) = y;
  if (system.symmetry_removed) {
    out[m] = lambda + gamma == 0.0 ? Complex(0.0) : Complex(system.coupling.cast<Complex>().dot(y)) / (lambda + gamma);
  }
  return out;
}

int krein_signature(const ReducedSystem& system, double gamma, Complex lambda, const Eigen::VectorXcd& reduced) {
  if (gamma > 0.0 || lambda.real() != 0.0) return 0;
  const Eigen::VectorXcd y = reduced.head(system.size());
  const double energy = (y.adjoint() * amended_stiffness(system) * y).real()(0) + lambda.imag() * lambda.imag() * y.squaredNorm();
  return sign(energy);
}

}  // namespace helicoseir::gyroscopic
