#pragma once
// The chain in space about a planar relative equilibrium q, in the rotating frame (issue 12):
//     (lambda^2 M + lambda (G + gamma M) + K) x = 0,
// G = 2 omega M J the Coriolis matrix, gamma an optional damping relative to the rotating frame.
// Dimensionless like the rest (l = mu = g = 1, omega = sqrt(alpha)): eigenvalues in sqrt(g/l).
//
// How: ReducedSystem.hpp removes the rotation symmetry exactly (its null vector g = J q and, undamped, its
// Jordan partner, by restricting to the M-orthogonal complement of g at fixed angular momentum) and
// projects onto the lowest stiffness modes of the in-plane and out-of-plane blocks (Method::Projection)
// or onto all of them (Method::Dense, the full problem for small meshes); QuadraticEigen.hpp solves the
// small dense problem keeping the Hamiltonian symmetry, so that a stable state's eigenvalues lie exactly on
// the imaginary axis.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ancf/DiscreteModel.hpp"
#include "ancf/ModalStability.hpp"

namespace helicoseir::gyroscopic {

enum class Method {
  Projection,  // Rayleigh-Ritz on the lowest basis_modes stiffness modes of each block (Spectra)
  Dense,       // every stiffness mode (dense eigen-solvers): the full problem
};

struct GyroscopicOptions {
  double damping = 0.0;        // gamma of D = gamma M, in sqrt(g/l)
  bool coriolis = true;        // false: G left out (then the spectrum is that of K alone)
  Method method = Method::Projection;
  int basis_modes = 16;        // stiffness modes per block for Method::Projection (with the static corrections)
  int eigenvalues = 12;        // listed at least (every one with positive real part is listed too)
  bool eigenvectors = false;   // also each listed eigenvalue's eigenvector (GyroscopicSpectrum::eigenvectors)
  ancf::StabilityOptions eigen_solver;  // Spectra's tolerance and restarts for the stiffness modes

  void validate() const;       // InputError for a negative or non-finite damping or counts below 1
};

enum class Status { Converged, Failed };
enum class Failure {
  None,
  NotPlanar,          // q leaves the plane z = 0: the reduction needs a planar relative equilibrium
  StiffnessModes,     // a block's stiffness modes were not found (Spectra or the dense solver)
  QuadraticSpectrum,  // the dense solver of the reduced problem did not converge
};
enum class Verdict {
  Stable,      // no eigenvalue with positive real part (undamped: all on the imaginary axis)
  Divergence,  // the most unstable eigenvalue is real
  Flutter,     // the most unstable eigenvalue is complex (undamped: a quadruple off the axis)
};

struct GyroscopicSpectrum {
  Status status = Status::Failed;
  Failure failure = Failure::None;
  std::string detail;                            // for people: what the failed solver said

  // One of each conjugate pair (imaginary part >= 0), smallest modulus first: at least `eigenvalues` of
  // them and every one with positive real part.
  std::vector<std::complex<double>> eigenvalues;
  std::vector<int> krein;                        // per listed eigenvalue: +1, -1 on the axis, 0 off it
  // With options.eigenvectors: column j is the eigenvector x of eigenvalues[j] in the model's full
  // coordinates (dof rows), x^H M x = 1, its largest |component| (the first, if several) real positive.
  // A Ritz vector of the projection: its residual against the full matrices is the projection's error.
  Eigen::MatrixXcd eigenvectors;
  int unstable_count = 0;                        // eigenvalues with Re > 0 in the whole spectrum (pairs count 2)
  double max_real_part = 0.0;                    // over the whole spectrum, the symmetry excluded
  Verdict verdict = Verdict::Stable;
  double growth_rate = 0.0;                      // Re of the most unstable eigenvalue (0 when stable)
  double frequency = 0.0;                        // its |Im| (0 when stable or divergent)

  int negative_in_plane = 0;                     // negative stiffness eigenvalues of the in-plane block
  int negative_out_of_plane = 0;                 // ... of the out-of-plane block, the symmetry excluded
  std::vector<double> in_plane_stiffness;        // K v = mu M v in plane, ascending: the computed modes (and
                                                 // the Ritz values of the static correction, far above)
  std::vector<double> out_of_plane_stiffness;    // out of plane on the complement of g, ascending

  int basis_size = 0;                            // columns of the reduced basis
  bool symmetry_removed = false;                 // false for the vertical state (the rotation fixes it)
  double symmetry_residual = 0.0;                // |K g| / |M g| of the removed direction (round-off)

  bool converged() const { return status == Status::Converged; }
  int negative_stiffness() const { return negative_in_plane + negative_out_of_plane; }
};

// The spectrum at the planar relative equilibrium q of `model` (a model in space; the planar equilibrium
// embedded at z = 0, e.g. analyze_equilibrium<3>(...).q). Throws InputError for invalid options or a q
// whose size is not the model's dof.
template <ancf::DiscreteChainModel Model>
GyroscopicSpectrum gyroscopic_spectrum(const Model& model, const Eigen::VectorXd& q, const GyroscopicOptions& options);

}  // namespace helicoseir::gyroscopic
