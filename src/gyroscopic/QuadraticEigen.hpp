#pragma once
// The eigenvalues of a reduced system (ReducedSystem.hpp); the eigenvector and Krein signature of one.
//
// Structure. Undamped, the spectrum is Hamiltonian: with lambda also -lambda, conj(lambda), -conj(lambda).
// - Without the Coriolis force the problem is y'' + Kh y = 0 with Kh diagonal in the modal basis, so
//   lambda^2 = -mu exactly: lambda = +-i sqrt(mu) or +-sqrt(-mu), on the axes by construction.
// - With it, the real companion matrix is solved by real Schur (Eigen's EigenSolver), which keeps
//   lambda -> conj(lambda) exactly but not lambda -> -conj(lambda). That one is restored by pairing each
//   eigenvalue with the computed eigenvalue nearest to its reflection -conj(lambda): one that is its own
//   nearest is a simple imaginary eigenvalue, which a Hamiltonian perturbation cannot move off the axis, so
//   its real part is the round-off of a non-structured solver and is set to zero; the others are averaged
//   with their partner (real pairs, quadruples). No tolerance decides: a quadruple whose real part exceeds
//   the solver's error in the eigenvalue has its partner nearer than itself.
// - Damped (gamma > 0) nothing is symmetric: the companion of (y, y', b) is solved as it is.
// The companions are scaled by sqrt|Kh_ii| on the displacements (the modal coordinates' natural unit),
// so that the eigenvalues near the origin keep their relative accuracy next to the stiff (axial) modes of
// a complete basis, whose |lambda|^2 reaches EA / h^2.
//
// Krein signature of an eigenvalue i W on the axis with eigenvector x: the sign of the mode's energy
// x^* (K + W^2 M) x, which in the reduced undamped coordinates is y^* (Kh + h h^T + W^2 I) y (the symmetry
// direction's share a = h^T y / lambda is included). 0 off the axis and in the damped problem.
#include <complex>
#include <vector>

#include "gyroscopic/ReducedSystem.hpp"

namespace helicoseir::gyroscopic {

struct Eigenpairs {
  bool converged = false;
  std::vector<std::complex<double>> values;  // the whole spectrum (conjugates included), unsorted
};

// gamma: the damping D = gamma M. A system with G = 0 (exactly: the Coriolis force left out, or omega = 0)
// takes the lambda^2 = -mu route. Eigenvalues only: the eigen-solver's vectors would cost half as much
// again, and only the listed eigenvalues need one.
Eigenpairs quadratic_eigenvalues(const ReducedSystem& system, double gamma);

// The eigenvector of the eigenvalue lambda in the reduced coordinates: y (the basis W) and, when a symmetry
// is removed, a last entry a, the share of g_hat (a = h^T y / (lambda + gamma)); |y| = 1. By inverse
// iteration on the reduced quadratic problem (m x m, complex).
Eigen::VectorXcd reduced_eigenvector(const ReducedSystem& system, double gamma, std::complex<double> lambda);

// The Krein signature of lambda with its reduced eigenvector: +1 or -1 on the imaginary axis of the
// undamped problem, 0 off it or when damped.
int krein_signature(const ReducedSystem& system, double gamma, std::complex<double> lambda,
                    const Eigen::VectorXcd& reduced);

}  // namespace helicoseir::gyroscopic
