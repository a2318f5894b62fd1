#pragma once
// LDL^T of a symmetric matrix in band storage, without pivoting, for the Newton matrix of the planar
// chain c M + (1 - alpha_f) K. Its coordinates are numbered node by node along the chain, so it is banded
// (7 entries below the diagonal for the planar cable) and the factor fills nothing outside the band; a
// dense band needs no symbolic analysis, no index lists and no permutation, which makes the factorization
// and the solves several times cheaper than a general sparse LDL^T at this size (a few hundred unknowns).
// Like any LDL^T without pivoting it needs nonzero leading pivots: the effective matrix has them, its
// mass term dominates at the steps the integrator takes (the sparse LDL^T it replaces had none either).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace helicoseir::dynamics {

class BandLdlt {
 public:
  // Factorizes the symmetric `a` from its lower triangle (column-major storage; the band is the widest of
  // a's stored entries). False, leaving no usable factor, when a pivot is zero.
  bool factorize(const Eigen::SparseMatrix<double>& a);
  // x = A^-1 rhs with the last successful factorization.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;
  int bandwidth() const { return bandwidth_; }

 private:
  int bandwidth_ = 0;
  // Column k, bandwidth + 1 values from k (bandwidth + 1): D(k, k), then L(k + 1, k) ... L(k + bandwidth, k)
  // (entries past the last row stay zero).
  std::vector<double> band_;
};

}  // namespace helicoseir::dynamics
