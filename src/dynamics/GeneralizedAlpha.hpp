#pragma once
// Generalized-alpha time stepping (Chung & Hulbert 1993) for MechanicalSystem. Chosen for the stiff
// cable: it is implicit and unconditionally stable, second-order accurate for the slow lateral motion,
// and its high-frequency dissipation (spectral radius rho_infinity at h -> infinity) removes the
// unresolved axial vibrations that an almost inextensible chain carries, which the trapezoidal rule
// (rho_infinity = 1) would keep forever. Each step solves the balance at the intermediate times
// t_{n+1-alpha_m}, t_{n+1-alpha_f} by Newton with the analytic tangent; the effective matrix
// c M + c_v G + (1 - alpha_f) K has a fixed sparsity pattern, so its symbolic factorization is computed
// once, and it is assembled in place on that pattern (the union of those of K, M and G) with the same
// operations as the sum of the three matrices, so the numbers do not depend on how it is stored. It is
// symmetric (a band LDL^T) unless the system has gyroscopic forces G (then sparse LU).
#include <Eigen/SparseLU>
#include <vector>

#include "dynamics/BandLdlt.hpp"
#include "dynamics/MechanicalSystem.hpp"

namespace helicoseir::dynamics {

struct GeneralizedAlphaOptions {
  double rho_infinity = 0.6;       // spectral radius for h -> infinity, in [0, 1]
  int max_newton_iterations = 8;
  double newton_tolerance = 1e-10;  // on max|dq| relative to max(1, max|q|)
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double last_correction = 0.0;  // relative max|dq| of the last iteration
};

class GeneralizedAlpha {
 public:
  GeneralizedAlpha(const MechanicalSystem& system, GeneralizedAlphaOptions options = {});

  const MechanicalSystem& system() const { return system_; }
  const GeneralizedAlphaOptions& options() const { return options_; }
  double alpha_m() const { return alpha_m_; }
  double alpha_f() const { return alpha_f_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }

  // The state at t with the acceleration that satisfies the equation of motion.
  State initial_state(double t, Vector q, Vector v) const;

  // Advances `current` by h into `next`; `next` is meaningful only when the report says converged.
  NewtonReport step(const State& current, double h, State& next);

  // Estimate of the local displacement error of the last step, current -> next: the Zienkiewicz-Xie
  // estimate h^2 (beta - 1/6) (a_{n+1} - a_n), filtered through the Newton matrix as in Radau5,
  // S^-1 c M e. The filter leaves the resolved modes alone and scales an unresolved mode of frequency w by
  // about 1/(w h)^2, so that its large algorithmic acceleration, which the scheme damps out anyway, does
  // not force the step down to resolve it.
  Vector local_error(const State& current, const State& next, double h) const;

 private:
  // effective_ = (1 - alpha_f) K(q_f) + mass_coefficient_ M + gyroscopic_coefficient G.
  void assemble_effective(const Vector& q_f, double gyroscopic_coefficient);
  // The union pattern of K (as stiffness_ holds it), M and G, and where each of their entries sits in it.
  void build_effective_pattern();
  bool stiffness_pattern_changed() const;
  void factorize(double h);
  Vector solve(const Vector& rhs) const;

  const MechanicalSystem& system_;
  GeneralizedAlphaOptions options_;
  double alpha_m_, alpha_f_, beta_, gamma_;
  BandLdlt symmetric_solver_;  // the coordinates run along the chain: the matrix is banded
  Eigen::SparseLU<SparseMatrix> gyroscopic_solver_;  // used when system_.gyroscopic() is set
  Eigen::Index analyzed_nonzeros_ = -1;  // of the pattern gyroscopic_solver_ analyzed
  double mass_coefficient_ = 0.0;  // c in the last Newton matrix c M + (1 - alpha_f) K
  SparseMatrix stiffness_;         // K of the last iteration, its storage reused
  SparseMatrix effective_;         // the Newton matrix on the union pattern
  std::vector<int> stiffness_pattern_;  // stiffness_'s outer then inner indices, when the slots were made
  // Position in effective_'s values of each stored entry of K, M and G, in their storage order.
  std::vector<int> stiffness_slots_, mass_slots_, gyroscopic_slots_;
};

}  // namespace helicoseir::dynamics
