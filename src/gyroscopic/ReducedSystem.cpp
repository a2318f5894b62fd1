#include "gyroscopic/ReducedSystem.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ancf/CableModel.hpp"
#include "common/Errors.hpp"

namespace helicoseir::gyroscopic {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Component 2 of each block of three is z, out of the plane of the equilibrium.
bool is_out_of_plane(Eigen::Index i) { return i % 3 == 2; }

std::vector<int> block_indices(Eigen::Index dof, bool out_of_plane) {
  std::vector<int> indices;
  for (Eigen::Index i = 0; i < dof; ++i) {
    if (is_out_of_plane(i) == out_of_plane) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

// The rows `rows` and columns `cols` of a, in that order.
SparseMatrix block(const SparseMatrix& a, const std::vector<int>& rows, const std::vector<int>& cols) {
  const auto positions = [&](const std::vector<int>& indices) {
    std::vector<int> position(static_cast<std::size_t>(a.rows()), -1);
    for (std::size_t k = 0; k < indices.size(); ++k) position[static_cast<std::size_t>(indices[k])] = static_cast<int>(k);
    return position;
  };
  const std::vector<int> row_position = positions(rows), col_position = positions(cols);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int col = 0; col < a.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(a, col); it; ++it) {
      const int r = row_position[static_cast<std::size_t>(it.row())];
      const int c = col_position[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) triplets.emplace_back(r, c, it.value());
    }
  }
  SparseMatrix b(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  b.setFromTriplets(triplets.begin(), triplets.end());
  return b;
}

SparseMatrix block(const SparseMatrix& a, const std::vector<int>& indices) { return block(a, indices, indices); }

// The rows `indices` of a.
Eigen::MatrixXd rows_of(const Eigen::MatrixXd& a, const std::vector<int>& indices) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(indices.size()), a.cols());
  for (std::size_t k = 0; k < indices.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = a.row(indices[k]);
  return out;
}

struct BlockBasis {
  Eigen::MatrixXd vectors;  // M-orthonormal
  Eigen::VectorXd values;   // V^T K V, its diagonal (the basis diagonalizes it)
};

// Below the lowest eigenvalue of a tensioned chain, -omega^2 - g/l, as for the planar analysis; the shift
// sits below it by the margin modal_analysis uses.
double lower_bound(double omega) { return -omega * omega - 1.0; }
double shift(double omega) { return lower_bound(omega) - 0.1 * std::max(1.0, std::abs(lower_bound(omega))); }

// Whether a block of n coordinates is taken whole.
bool complete(int n, const BasisOptions& options) { return options.basis == Basis::Complete || options.modes + 2 >= n; }

// Stiffness modes of one block: the lowest `modes` by Spectra, or all of them densely (also when the block
// is too small for a Krylov method to leave anything out). The dense solver works on the inverted pencil
// M v = nu (K - sigma M) v, nu = 1 / (mu - sigma), with sigma below the spectrum as for Spectra: the low
// modes are then its large eigenvalues, accurate relative to themselves rather than to the axial
// stiffness (eps EA / h^2 in mu from K v = mu M v directly).
BlockBasis block_modes(const SparseMatrix& k, const SparseMatrix& m, double omega, const BasisOptions& options) {
  const int n = static_cast<int>(k.rows());
  if (complete(n, options)) {
    const double sigma = shift(omega);
    const Eigen::MatrixXd shifted = Eigen::MatrixXd(k) - sigma * Eigen::MatrixXd(m);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(m), shifted};
    if (dense.info() != Eigen::Success) throw ConvergenceError("the dense eigen-solver of a stiffness block failed");
    // Largest nu first: lowest mu first.
    const Eigen::VectorXd mu = (sigma + dense.eigenvalues().reverse().array().inverse()).matrix();
    return {dense.eigenvectors().rowwise().reverse(), mu};
  }
  ancf::StabilityOptions spectra = options.eigen_solver;
  spectra.eigenvalues = options.modes;
  const ancf::ModalResult modes = ancf::modal_analysis(k, m, lower_bound(omega), spectra);
  return {modes.eigenvectors, Eigen::Map<const Eigen::VectorXd>(modes.eigenvalues.data(), static_cast<Eigen::Index>(modes.eigenvalues.size()))};
}

// The span of v without the direction g (an M-unit vector): a Householder reflection maps g's coefficients
// in v to the first axis, the other columns span their complement, and a last step makes them
// M-orthogonal to g itself (not only to its part in the span).
Eigen::MatrixXd without_direction(const Eigen::MatrixXd& v, const SparseMatrix& m, const Eigen::VectorXd& g) {
  const Eigen::VectorXd mg = m * g;
  const Eigen::VectorXd coefficients = v.transpose() * mg;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(coefficients);
  const Eigen::MatrixXd q = qr.householderQ();
  Eigen::MatrixXd complement = v * q.rightCols(q.cols() - 1);
  complement -= g * (mg.transpose() * complement);
  return complement;
}


// Eigenvectors as they are, scaled to M-unit length, with the eigen-solver's values: no rotation among
// them, which would mix the low modes with the stiff ones, and no Rayleigh quotients, whose error from the
// vectors' small error in the stiff (axial) directions is that error squared times EA / h^2.
BlockBasis modal_basis(const BlockBasis& modes, const SparseMatrix& m) {
  const Eigen::VectorXd norms = (modes.vectors.array() * (m * modes.vectors).array()).colwise().sum().sqrt().transpose();
  return {modes.vectors * norms.cwiseInverse().asDiagonal(), modes.values};
}

// An M-orthonormal basis of span(v): from the eigen-decomposition of the Gram matrix of the M-unit
// columns, directions whose Gram eigenvalue is below round-off (columns dependent on the others) dropped.
Eigen::MatrixXd m_orthonormal(const Eigen::MatrixXd& v, const SparseMatrix& m) {
  const Eigen::VectorXd norms = (v.array() * (m * v).array()).colwise().sum().sqrt().transpose();
  const Eigen::MatrixXd unit = v * norms.cwiseMax(std::numeric_limits<double>::min()).cwiseInverse().asDiagonal();
  const Eigen::MatrixXd gram = unit.transpose() * (m * unit);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (gram + gram.transpose()));
  const Eigen::VectorXd s = eigen.eigenvalues();
  Eigen::Index dropped = 0;
  while (dropped < s.size() && s[dropped] <= 1e-12 * s[s.size() - 1]) ++dropped;
  const Eigen::Index kept = s.size() - dropped;
  return unit * eigen.eigenvectors().rightCols(kept) * s.tail(kept).cwiseSqrt().cwiseInverse().asDiagonal();
}

// Rayleigh-Ritz on span(v): an M-orthonormal basis in which the projected stiffness is diagonal. For a
// span whose stiffness is of one order (the out-of-plane modes, the static correction).
BlockBasis rayleigh_ritz(const Eigen::MatrixXd& v, const SparseMatrix& k, const SparseMatrix& m) {
  const Eigen::MatrixXd orthonormal = m_orthonormal(v, m);
  Eigen::MatrixXd projected = orthonormal.transpose() * (k * orthonormal);
  projected = 0.5 * (projected + projected.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(projected);
  return {orthonormal * eigen.eigenvectors(), eigen.eigenvalues()};
}

// The lowest in-plane modes miss the stiff axial ones, which respond quasi-statically to the Coriolis forces
// of the out-of-plane motion (on a curved chain part of them is tangential). The responses
// (K - sigma M)^-1 f to those forces (modal truncation augmentation; the shift keeps the solve definite at
// a bifurcation point), made M-orthogonal to the modes `against`, add them in a block of their own.
BlockBasis static_correction(const Eigen::MatrixXd& against, const SparseMatrix& k, const SparseMatrix& m,
                             double sigma, const Eigen::MatrixXd& forces) {
  const SparseMatrix shifted = k - sigma * m;
  const ancf::BandedLdlt ldlt(shifted);
  if (ldlt.info() != Eigen::Success) throw ConvergenceError("the shifted stiffness of a block is singular");
  Eigen::MatrixXd response = ldlt.solve(forces);
  for (int pass = 0; pass < 2; ++pass) response -= against * (against.transpose() * (m * response));
  return rayleigh_ritz(response, k, m);
}

BlockBasis concatenated(const BlockBasis& a, const BlockBasis& b) {
  BlockBasis c;
  c.vectors.resize(a.vectors.rows(), a.vectors.cols() + b.vectors.cols());
  c.vectors << a.vectors, b.vectors;
  c.values.resize(a.values.size() + b.values.size());
  c.values << a.values, b.values;
  return c;
}

// The columns of `block` as full-space vectors (zero outside `indices`), into `out` from column `first`.
void embed(const Eigen::MatrixXd& block, const std::vector<int>& indices, Eigen::Index first, Eigen::MatrixXd& out) {
  for (std::size_t k = 0; k < indices.size(); ++k) {
    out.block(indices[k], first, 1, block.cols()) = block.row(static_cast<Eigen::Index>(k));
  }
}

ReducedSystem reduce_or_throw(const Linearization& lin, const BasisOptions& options) {
  const Eigen::Index dof = lin.stiffness.rows();
  const std::vector<int> in_plane = block_indices(dof, false);
  const std::vector<int> out_of_plane = block_indices(dof, true);
  const SparseMatrix k_in = block(lin.stiffness, in_plane), m_in = block(lin.mass, in_plane);
  const SparseMatrix k_out = block(lin.stiffness, out_of_plane), m_out = block(lin.mass, out_of_plane);
  // The Coriolis force couples the blocks only (it turns y into z); its blocks within each are zero.
  const SparseMatrix g_plane_normal = block(lin.gyroscopic, in_plane, out_of_plane);
  const SparseMatrix g_normal_plane = block(lin.gyroscopic, out_of_plane, in_plane);

  ReducedSystem r;
  Eigen::MatrixXd normal_modes = block_modes(k_out, m_out, lin.omega, options).vectors;
  Eigen::VectorXd g_hat;
  r.symmetry_removed = lin.symmetry.squaredNorm() > 0.0;
  if (r.symmetry_removed) {
    g_hat = lin.symmetry / std::sqrt(lin.symmetry.dot(lin.mass * lin.symmetry));
    // g is out of plane at a planar state: its in-plane part (-z of q) is zero.
    normal_modes = without_direction(normal_modes, m_out, rows_of(g_hat, out_of_plane));
    r.symmetry_residual = (lin.stiffness * g_hat).norm() / (lin.mass * g_hat).norm();
  }
  BlockBasis normal = rayleigh_ritz(normal_modes, k_out, m_out);
  BlockBasis plane = modal_basis(block_modes(k_in, m_in, lin.omega, options), m_in);
  if (lin.gyroscopic.nonZeros() > 0) {
    // Each block's truncated modes respond to the Coriolis forces of the other block's modes (computed
    // before either is corrected); the out-of-plane responses stay M-orthogonal to g as well. The in-plane
    // ones also respond to the Coriolis force of the rotation itself, G g_hat, which enters the amended
    // stiffness through h = W^T G g_hat: without that response h loses the force's stiff (axial) part and
    // the window edges move by up to 9e-5 from the full problem's (128 elements; with it, 2e-6).
    Eigen::MatrixXd on_plane(in_plane.size(), normal.vectors.cols() + (r.symmetry_removed ? 1 : 0));
    on_plane.leftCols(normal.vectors.cols()) = g_plane_normal * normal.vectors;
    if (r.symmetry_removed) on_plane.rightCols(1) = g_plane_normal * rows_of(g_hat, out_of_plane);
    const Eigen::MatrixXd on_normal = g_normal_plane * plane.vectors;
    if (!complete(static_cast<int>(in_plane.size()), options)) {
      plane = concatenated(plane, static_correction(plane.vectors, k_in, m_in, shift(lin.omega), on_plane));
    }
    if (!complete(static_cast<int>(out_of_plane.size()), options)) {
      Eigen::MatrixXd against = normal.vectors;
      if (r.symmetry_removed) {
        against.conservativeResize(Eigen::NoChange, against.cols() + 1);
        against.col(against.cols() - 1) = rows_of(g_hat, out_of_plane);
      }
      normal = concatenated(normal, static_correction(against, k_out, m_out, shift(lin.omega), on_normal));
    }
  }
  r.in_plane_size = static_cast<int>(plane.values.size());
  r.basis = Eigen::MatrixXd::Zero(dof, plane.vectors.cols() + normal.vectors.cols());
  embed(plane.vectors, in_plane, 0, r.basis);
  embed(normal.vectors, out_of_plane, plane.vectors.cols(), r.basis);
  r.stiffness.resize(r.basis.cols());
  r.stiffness << plane.values, normal.values;
  // By blocks, on the columns that are not zero there: K is block diagonal at a planar state, G couples
  // the blocks only. The modes' residuals are small against (K - sigma M)^-1, not in the stiff directions
  // that the static correction spans: their coupling to it is kept.
  const Eigen::Index p = plane.vectors.cols(), n = normal.vectors.cols();
  r.coupled_stiffness = Eigen::MatrixXd::Zero(p + n, p + n);
  r.coupled_stiffness.topLeftCorner(p, p) = plane.vectors.transpose() * (k_in * plane.vectors);
  r.coupled_stiffness.bottomRightCorner(n, n) = normal.vectors.transpose() * (k_out * normal.vectors);
  r.coupled_stiffness = 0.5 * (r.coupled_stiffness + r.coupled_stiffness.transpose()).eval();
  r.coupled_stiffness.diagonal() = r.stiffness;  // the eigen-solver's values (modal_basis)
  r.gyroscopic = Eigen::MatrixXd::Zero(p + n, p + n);
  r.gyroscopic.topRightCorner(p, n) = plane.vectors.transpose() * (g_plane_normal * normal.vectors);
  r.gyroscopic.bottomLeftCorner(n, p) = normal.vectors.transpose() * (g_normal_plane * plane.vectors);
  r.gyroscopic = 0.5 * (r.gyroscopic - r.gyroscopic.transpose()).eval();
  if (r.symmetry_removed) {
    // g is out of plane: G g is in plane.
    r.coupling = Eigen::VectorXd::Zero(p + n);
    r.coupling.head(p) = plane.vectors.transpose() * (g_plane_normal * rows_of(g_hat, out_of_plane));
    r.symmetry_direction = g_hat;
  }
  r.converged = true;
  return r;
}

}  // namespace

ReducedSystem reduce(const Linearization& linearization, const BasisOptions& options) {
  try {
    return reduce_or_throw(linearization, options);
  } catch (const ConvergenceError& e) {
    ReducedSystem failed;
    failed.failure = e.what();
    return failed;
  }
}

double out_of_plane_extent(const Eigen::VectorXd& q) {
  double z = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (is_out_of_plane(i)) z = std::max(z, std::abs(q[i]));
  }
  const double scale = q.lpNorm<Eigen::Infinity>();
  return scale > 0.0 ? z / scale : 0.0;
}

}  // namespace helicoseir::gyroscopic
