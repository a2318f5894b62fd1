#pragma once
// The linearization of the chain in space at a planar relative equilibrium, with the rotation symmetry
// removed and projected onto stiffness modes: the small, dense system the gyroscopic spectrum is solved on.
//
// Symmetry. Rotating the equilibrium q about the axis gives the null vector g = J q of K (purely out of
// plane: z = y0). Multiplying M x'' + (G + gamma M) x' + K x = 0 by g^T gives, since g^T K = 0 and
// g^T G g = 0, a conservation law: c = g^T M x' + g^T G x + gamma g^T M x is constant. Writing
// x = W y + a g_hat with W an M-orthonormal basis of the M-orthogonal complement of g (g_hat = g / |g|_M),
// the rotation angle a drops out of every force (K g = 0), so the system closes on y, y' and b = a':
//     y'' + (Gh + gamma I) y' + Kh y + h b = 0,      b' = h^T y' - gamma b,
// with Kh = W^T K W, Gh = W^T G W (skew) and h = W^T G g_hat. Dropping a removes the eigenvalue 0 of the
// symmetry direction (g, 0) exactly, whatever the round-off in K g. Undamped (gamma = 0) every eigenmode
// with lambda != 0 has c = 0, i.e. b = h^T y, and the system becomes the gyroscopic one
//     y'' + Gh y' + (Kh + h h^T) y = 0
// (Kh + h h^T is the second variation of the amended potential: the angular momentum about the axis held
// fixed), which also removes the Jordan partner of the symmetry (the neighbouring relative equilibrium at
// another rate, drifting in angle). Both forms have exactly the eigenvalues of the full problem other than
// the symmetry's.
//
// Projection. At a planar state K and M decouple into an in-plane (x, y) block and an out-of-plane (z)
// block; G couples y with z. W is made of the lowest stiffness modes of each block (K v = mu M v; Spectra
// shift-invert). The out-of-plane ones have g removed from their span by a Householder reflection that
// maps the coefficients of g to the first axis, and a Rayleigh-Ritz step diagonalizes the stiffness on the
// rest. The in-plane ones are taken as they are, with the eigen-solver's values, and the lowest modes miss
// the stiff axial ones, which respond quasi-statically to the Coriolis forces of the out-of-plane motion:
// the static responses to those forces are added (modal truncation augmentation), with their stiffness
// coupling to the modes kept, and the response to the Coriolis force of the rotation, G g_hat, which enters
// through h (without it h loses that force's axial part: eigenvalues 6.5e-7 relative off the full
// problem's at EA = 1e6, window edges 9e-5); likewise the out-of-plane block gets the responses of its
// truncated modes to the Coriolis forces of the in-plane modes (M-orthogonal to g). What the correction
// leaves is the dynamic part of the truncated modes' response: the listed eigenvalues agree with the full
// problem's to 1e-8 relative at EA = 1e4 to 1e7 (24 elements), a window's edge to 1e-8 (tests/gyroscopic).
// With Basis::Complete every mode of each block is taken (dense eigen-solvers on the inverted pencil): the
// full problem in modal coordinates, for small meshes and for testing the projection.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "ancf/ModalStability.hpp"

namespace helicoseir::gyroscopic {

// The model's matrices at a planar relative equilibrium q, coordinates in blocks of three (x along the
// axis, y in the plane of the equilibrium, z out of it), as CableModel<3> numbers them.
struct Linearization {
  Eigen::SparseMatrix<double> stiffness;   // K, symmetric
  Eigen::SparseMatrix<double> mass;        // M, symmetric positive definite
  Eigen::SparseMatrix<double> gyroscopic;  // G, skew (zero without the Coriolis force)
  Eigen::VectorXd symmetry;                // g = J q: zero for the vertical state, which the rotation fixes
  double omega = 0.0;
};

enum class Basis { LowestModes, Complete };

struct BasisOptions {
  Basis basis = Basis::LowestModes;
  int modes = 16;                      // per block, for LowestModes
  ancf::StabilityOptions eigen_solver; // Spectra's tolerance and restarts (its `eigenvalues` is `modes`)
};

struct ReducedSystem {
  bool converged = false;
  std::string failure;                 // why the block eigen-solver failed, for people
  Eigen::MatrixXd basis;               // W: dof x m, M-orthonormal, M-orthogonal to g; in-plane columns first
  Eigen::VectorXd stiffness;           // the stiffness of each column, in-plane ones first: diag(Kh)
  Eigen::MatrixXd coupled_stiffness;   // Kh = W^T K W: diagonal up to the modes' residuals against the static correction
  Eigen::MatrixXd gyroscopic;          // Gh = W^T G W
  Eigen::VectorXd coupling;            // h = W^T G g_hat (empty when no symmetry is removed)
  Eigen::VectorXd symmetry_direction;  // g_hat = g / |g|_M (empty when no symmetry is removed)
  int in_plane_size = 0;               // the first in_plane_size columns of W are in plane
  bool symmetry_removed = false;
  double symmetry_residual = 0.0;      // |K g_hat| / |M g_hat|: the rate the reduction takes to be zero

  int size() const { return static_cast<int>(stiffness.size()); }
};

// The reduced, projected system of `linearization` (see the header comment).
ReducedSystem reduce(const Linearization& linearization, const BasisOptions& options);

// Largest |z| of a state relative to its largest coordinate (the state is planar when this is zero).
double out_of_plane_extent(const Eigen::VectorXd& q);

}  // namespace helicoseir::gyroscopic
