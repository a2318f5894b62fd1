#pragma once
// The one description of a chain that every stage reads: what it is made of and how it is held and turned.
// Consistent units: SI, or dimensionless with l = mu = g = 1 (then alpha = omega^2).
//
// The solvers support the uniform chain without tip mass for now (require_uniform says so to a caller
// that passes anything else); density along the chain and a tip mass enter in two places later: the
// continuum right-hand side (shooting) and the element quadrature (ancf).
#include <vector>

namespace helicoseir::chain {

struct ChainProperties {
  double length = 1.0;                // l
  double density = 1.0;               // mu, mass per length (at the top when relative_density is set)
  // Mass per length relative to `density` at points equally spaced in s / l from the top (first) to the
  // free end (last), linear in between; empty: the uniform chain.
  std::vector<double> relative_density;
  double tip_mass = 0.0;              // a point mass at the free end
  double axial_stiffness = 1e6;       // EA; the default EA/(mu g l) = 1e6 is nearly inextensible
  double bending_stiffness = 0.0;     // EI (the paper's chain has none)
  double gravity = 1.0;               // g, along +x (down)
  double omega = 0.0;                 // rotation rate about the x axis

  double alpha() const { return omega * omega * length / gravity; }
  // mu(s), s the arc length from the top.
  double mass_per_length(double s) const;
  bool uniform() const { return relative_density.empty() && tip_mass == 0.0; }
  // Throws InputError naming the first property out of range.
  void validate() const;
};

// Throws InputError naming `solver` when the chain is not uniform or carries a tip mass.
void require_uniform(const ChainProperties& chain, const char* solver);

// The dimensionless chain (l = mu = g = 1) at alpha, with the given stiffnesses.
ChainProperties dimensionless_chain(double alpha, double axial_stiffness = 1e6, double bending_stiffness = 0.0);

}  // namespace helicoseir::chain
