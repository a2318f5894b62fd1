#pragma once
// The interior zeros of y of an equilibrium and the self-similar parts below them (formulation notes,
// "Self-similarity"): the part between the free end and the k-th node counted from the free end, at
// distance z_k from it, is a mode-k helicoseir of length z_k at the same omega, so at alpha' = alpha z_k.
// Its free-end slope is the chain's (tan is scale invariant) and its top slope is the chain's at the node.
#include <vector>

#include "shooting/ShootingSolver.hpp"

namespace helicoseir::shooting {

struct Subchain {
  double node = 0.0;    // arc length of the node from the top, / l
  double length = 0.0;  // length of the part below the node, / l (= z_k)
  double alpha = 0.0;   // alpha * length: the part's own alpha
  int mode = 0;         // k: the nodes between the free end and this one, this one included
  double t_top = 0.0;   // tan of the slope at the node: the part's top slope
};

struct NodeStructure {
  std::vector<double> nodes;        // s ascending (from the top)
  std::vector<Subchain> subchains;  // one per node, in the same order
};

// The n - 1 interior zeros of y = (tau + z tau') / alpha, each to the rounding of the integration.
// Throws ConvergenceError if the sign changes found do not match the shot's node count.
NodeStructure find_nodes(const ShootingSolver& solver, double tau_free, double alpha);
NodeStructure find_nodes(const ShootingSolver& solver, const Equilibrium& e);

}  // namespace helicoseir::shooting
