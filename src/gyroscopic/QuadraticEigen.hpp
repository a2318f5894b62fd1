#pragma once
// The eigenvalues of a reduced system (ReducedSystem.hpp), each with the Krein signature of an imaginary one.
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
  std::vector<int> krein;                    // per value: +1, -1, or 0 off the axis
  // Per value, when asked: its eigenvector in the reduced coordinates, y (the basis W) and, when a
  // symmetry is removed, a last row a (the share of g_hat), unnormalized.
  Eigen::MatrixXcd vectors;
};

// gamma: the damping D = gamma M. A system with G = 0 (exactly: the Coriolis force left out, or omega = 0)
// takes the lambda^2 = -mu route. `vectors`: fill Eigenpairs::vectors.
Eigenpairs quadratic_eigenvalues(const ReducedSystem& system, double gamma, bool vectors = false);

}  // namespace helicoseir::gyroscopic
