#include "dynamics/BandLdlt.hpp"

#include <algorithm>

namespace helicoseir::dynamics {

bool BandLdlt::factorize(const Eigen::SparseMatrix<double>& a) {
  const int n = static_cast<int>(a.cols());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* values = a.valuePtr();
  const auto column_end = [&](int k) { return a.isCompressed() ? outer[k + 1] : outer[k] + a.innerNonZeroPtr()[k]; };
  int width = 0;
  for (int k = 0; k < n; ++k) {
    if (column_end(k) > outer[k]) width = std::max(width, inner[column_end(k) - 1] - k);  // rows are sorted
  }
  bandwidth_ = width;
  const int stride = width + 1;
  band_.assign(static_cast<std::size_t>(stride) * n, 0.0);
  double* band = band_.data();
  for (int k = 0; k < n; ++k) {
    for (int p = outer[k]; p < column_end(k); ++p) {
      if (inner[p] >= k) band[k * stride + inner[p] - k] = values[p];
    }
  }
  // Right-looking: column k, still unscaled (A's column after the earlier updates), updates the trailing
  // columns k + j by A(k + i, k) A(k + j, k) / D(k) for i >= j, then becomes L's column.
  for (int k = 0; k < n; ++k) {
    double* column = band + k * stride;
    const double d = column[0];
    if (d == 0.0) return false;
    const int below = std::min(width, n - 1 - k);
    for (int j = 1; j <= below; ++j) {
      const double factor = column[j] / d;
      double* target = band + (k + j) * stride;
      for (int i = j; i <= below; ++i) target[i - j] -= factor * column[i];
    }
    for (int i = 1; i <= below; ++i) column[i] /= d;
  }
  return true;
}

Eigen::VectorXd BandLdlt::solve(const Eigen::VectorXd& rhs) const {
  const int n = static_cast<int>(rhs.size());
  const int stride = bandwidth_ + 1;
  const double* band = band_.data();
  Eigen::VectorXd x = rhs;
  for (int k = 0; k < n; ++k) {  // L y = rhs
    const int below = std::min(bandwidth_, n - 1 - k);
    for (int i = 1; i <= below; ++i) x[k + i] -= band[k * stride + i] * x[k];
  }
  for (int k = 0; k < n; ++k) x[k] /= band[k * stride];  // D z = y
  for (int k = n - 1; k >= 0; --k) {  // L^T x = z
    const int below = std::min(bandwidth_, n - 1 - k);
    double sum = 0.0;
    for (int i = 1; i <= below; ++i) sum += band[k * stride + i] * x[k + i];
    x[k] -= sum;
  }
  return x;
}

}  // namespace helicoseir::dynamics
