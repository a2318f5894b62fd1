#include "ancf/ModalStability.hpp"

#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <numeric>
#include <sstream>

#include "ancf/CableModel.hpp"
#include "common/Errors.hpp"

namespace helicoseir::ancf {

namespace {

// (K - sigma M)^{-1} x by a sparse LDL^T: K - sigma M is symmetric and banded, no LU needed.
class ShiftInvertLdlt {
 public:
  using Scalar = double;
  ShiftInvertLdlt(const Eigen::SparseMatrix<double>& k, const Eigen::SparseMatrix<double>& m) : k_(k), m_(m) {}
  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }
  void set_shift(double sigma) {
    shifted_ = k_ - sigma * m_;
    ldlt_.compute(shifted_);
    if (ldlt_.info() != Eigen::Success) {
      std::ostringstream msg;
      msg << "K - sigma M is singular at the eigen-solver's shift sigma = " << sigma;
      throw ConvergenceError(msg.str());
    }
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = ldlt_.solve(x);
  }

 private:
  const Eigen::SparseMatrix<double>& k_;
  const Eigen::SparseMatrix<double>& m_;
  Eigen::SparseMatrix<double> shifted_;
  BandedLdlt ldlt_;
};

// y = M x. The mass is stored in full, so the plain sparse product serves; Spectra's SparseSymMatProd reads
// one triangle through a self-adjoint view, which is slower, and the Lanczos iteration calls this several
// times per step (the M-inner products and the shift-invert operator).
class MassProduct {
 public:
  using Scalar = double;
  explicit MassProduct(const Eigen::SparseMatrix<double>& m) : m_(m) {}
  Eigen::Index rows() const { return m_.rows(); }
  Eigen::Index cols() const { return m_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd>(y_out, rows()).noalias() = m_ * Eigen::Map<const Eigen::VectorXd>(x_in, cols());
  }

 private:
  const Eigen::SparseMatrix<double>& m_;
};

}  // namespace

int negative_inertia(const Eigen::SparseMatrix<double>& symmetric) {
  const BandedLdlt ldlt(symmetric);
  if (ldlt.info() != Eigen::Success) {
    throw ConvergenceError("the LDL^T factorization of the tangent stiffness failed (a zero pivot: the "
                           "equilibrium sits on a bifurcation point); move alpha slightly");
  }
  const Eigen::VectorXd d = ldlt.vectorD();
  return static_cast<int>((d.array() < 0.0).count());
}

ModalResult modal_analysis(const Eigen::SparseMatrix<double>& stiffness, const Eigen::SparseMatrix<double>& mass,
                           double lower_bound, const StabilityOptions& options) {
  ModalResult result;
  result.inertia_unstable = negative_inertia(stiffness);
  const int n = static_cast<int>(stiffness.rows());
  const int nev = std::min(std::max(options.eigenvalues, result.inertia_unstable + 2), n - 2);
  const int ncv = std::min(std::max(2 * nev + 1, 20), n);
  // Strictly below the spectrum, by a margin that keeps K - sigma M well conditioned.
  const double sigma = lower_bound - 0.1 * std::max(1.0, std::abs(lower_bound));
  ShiftInvertLdlt op(stiffness, mass);
  MassProduct bop(mass);
  Spectra::SymGEigsShiftSolver<ShiftInvertLdlt, MassProduct, Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, nev, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.tolerance);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    std::ostringstream msg;
    msg << "the eigen-solver (Spectra shift-invert, " << nev << " eigenvalues, " << ncv
        << " Lanczos vectors, shift " << sigma << ") did not converge in " << options.max_restarts
        << " restarts; try fewer eigenvalues or more elements";
    throw ConvergenceError(msg.str());
  }
  const Eigen::VectorXd values = eigs.eigenvalues();
  const Eigen::MatrixXd vectors = eigs.eigenvectors();
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  result.eigenvectors.resize(n, static_cast<Eigen::Index>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i) {
    result.eigenvalues.push_back(values[order[i]]);
    result.eigenvectors.col(static_cast<Eigen::Index>(i)) = vectors.col(order[i]);
  }
  result.unstable_count =
      static_cast<int>(std::count_if(result.eigenvalues.begin(), result.eigenvalues.end(), [](double v) { return v < 0.0; }));
  return result;
}

}  // namespace helicoseir::ancf
