#include "shooting/ContinuumReference.hpp"

#include "linear/BesselLinearization.hpp"

namespace helicoseir::shooting {

ContinuumReference::ContinuumReference(const chain::ChainProperties& chain) {
  chain.validate();
  chain::require_uniform(chain, "the continuum theory (shooting, Bessel linearization)");
}

double ContinuumReference::critical_alpha(int mode) const { return linear::critical_alpha(mode); }

bool ContinuumReference::mode_exists(int mode, double alpha) const {
  return mode >= 1 && alpha > critical_alpha(mode);
}

int ContinuumReference::modes_at(double alpha) const { return linear::modes_below(alpha); }

double ContinuumReference::vertical_tension(double s) const { return 1.0 - s; }

Equilibrium ContinuumReference::vertical_state(double alpha) const {
  Equilibrium e;
  e.alpha = alpha;
  e.top_tension = vertical_tension(0.0);
  for (const double s : {0.0, 0.5, 1.0}) e.shape.push_back({s, s, 0.0, 0.0, vertical_tension(s)});
  e.x_free = 1.0;
  return e;
}

std::vector<double> ContinuumReference::vertical_eigenvalues(double alpha, int count) const {
  std::vector<double> lambda;
  for (int k = 1; k <= count; ++k) lambda.push_back(critical_alpha(k) - alpha);
  return lambda;
}

}  // namespace helicoseir::shooting
