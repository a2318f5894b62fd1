#pragma once
// What continuum theory says about a chain, in one place for every stage: where its modes are born
// (alpha_n), whether a mode exists at alpha, and the vertical state (its tension and the spectrum of its
// small lateral vibrations). For the uniform chain these are the Bessel results of BesselLinearization;
// a chain with a varying density or a tip mass changes them here, and every caller with them.
// Everything is dimensionless: alpha = omega^2 l / g, s and tensions per l and mu g l.
#include <vector>

#include "chain/ChainProperties.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {

class ContinuumReference {
 public:
  // Throws InputError for a chain the continuum solvers do not support yet (chain::require_uniform).
  explicit ContinuumReference(const chain::ChainProperties& chain = {});

  // alpha_n, where mode n (n >= 1) leaves the vertical state.
  double critical_alpha(int mode) const;
  // Mode n has a relative equilibrium at alpha: alpha > alpha_n.
  bool mode_exists(int mode, double alpha) const;
  // The number of modes that exist at alpha.
  int modes_at(double alpha) const;

  // Tension of the vertical state at arc length s from the top.
  double vertical_tension(double s) const;
  // The vertical state as an equilibrium of mode 0: its shape sampled at the top, the middle and the free
  // end (it is straight and its tension linear in s: the samples are exact, and a stretched start
  // integrated from them is close to the discrete equilibrium).
  Equilibrium vertical_state(double alpha) const;
  // The eigenvalues (in g / l) of its small lateral vibrations in the rotating frame, lowest first:
  // lambda_k = alpha_k - alpha, k = 1..count; negative ones are the unstable directions.
  std::vector<double> vertical_eigenvalues(double alpha, int count) const;
};

}  // namespace helicoseir::shooting
