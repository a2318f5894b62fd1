#pragma once
// The chain's stiffnesses as a user gives them (--ea, --ei, --density on the command line; ea=, ei=,
// density= in the Python module), with one meaning in every command that takes them: without a density
// they are dimensionless, EA / (mu g l) and EI / (mu g l^3); with the density mu in kg/m they are SI, EA in
// N and EI in N m^2, converted with the scales l and g. The defaults are the command's chain, applied in
// either case as that chain (not as a number in the unit of the other options).
#include <optional>

#include "common/Scales.hpp"

namespace helicoseir {

struct StiffnessInput {
  std::optional<double> ea;       // EA / (mu g l), or EA in N with a density
  std::optional<double> ei;       // EI / (mu g l^3), or EI in N m^2 with a density
  std::optional<double> density;  // mu in kg/m: makes ea and ei SI

  bool si() const { return density.has_value(); }
  // EA / (mu g l), or `fallback` (dimensionless) when ea is not given.
  double axial_ratio(const PhysicalScales& s, double fallback) const {
    if (!ea) return fallback;
    return si() ? *ea / (*density * s.gravity * s.length) : *ea;
  }
  // EI / (mu g l^3), 0 when ei is not given.
  double bending_ratio(const PhysicalScales& s) const {
    if (!ei) return 0.0;
    return si() ? *ei / (*density * s.gravity * s.length * s.length * s.length) : *ei;
  }
  // EA in N of a chain of mu kg/m, or `fallback_newtons` when ea is not given.
  double axial_newtons(double mu, const PhysicalScales& s, double fallback_newtons) const {
    if (!ea) return fallback_newtons;
    return si() ? *ea : *ea * mu * s.gravity * s.length;
  }
};

}  // namespace helicoseir
