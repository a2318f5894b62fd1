#pragma once
// Linear stability of a relative equilibrium in the rotating plane: M v'' + K v = 0 with the symmetric
// tangent stiffness K. Each generalized eigenvalue of K v = lambda M v is an oscillation at sqrt(lambda)
// (lambda > 0) or a divergence (lambda < 0); the number of negative ones is the number of unstable
// directions. The lowest eigenvalues come from Spectra in shift-invert mode (the axial part of the
// spectrum is of order EA and irrelevant); the count is cross-checked with the inertia of an LDL^T
// factorization of K, which by Sylvester's law has as many negative pivots as K has negative eigenvalues.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace helicoseir::ancf {

struct StabilityOptions {
  int eigenvalues = 6;       // at least this many of the lowest eigenvalues (more if more are negative)
  double tolerance = 1e-10;  // Spectra's relative tolerance
  int max_restarts = 1000;
};

struct ModalResult {
  std::vector<double> eigenvalues;   // the lowest ones, ascending, in 1/time^2
  Eigen::MatrixXd eigenvectors;      // matching columns, M-orthonormal
  int unstable_count = 0;            // negative eigenvalues found by the eigen-solver
  int inertia_unstable = 0;          // negative pivots of LDL^T(K)
  bool counts_agree() const { return unstable_count == inertia_unstable; }
};

// `stiffness` and `mass` symmetric (full storage), mass positive definite. `lower_bound` is a number at or
// below the lowest eigenvalue (for a tensioned cable -omega^2 - g/l); the shift sits there so that the
// eigenvalues nearest to it are the lowest. Throws ConvergenceError when Spectra does not converge.
ModalResult modal_analysis(const Eigen::SparseMatrix<double>& stiffness, const Eigen::SparseMatrix<double>& mass,
                           double lower_bound, const StabilityOptions& options = {});

// Number of negative pivots of the LDL^T factorization of a symmetric matrix.
int negative_inertia(const Eigen::SparseMatrix<double>& symmetric);

}  // namespace helicoseir::ancf
