#include "chain/ChainProperties.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "common/Errors.hpp"

namespace helicoseir::chain {

namespace {
void require_positive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << name << " = " << value << " is out of range: it must be a finite number > 0";
    throw InputError(msg.str());
  }
}

void require_non_negative(const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << name << " = " << value << " is out of range: it must be a finite number >= 0";
    throw InputError(msg.str());
  }
}
}  // namespace

double ChainProperties::mass_per_length(double s) const {
  if (relative_density.empty()) return density;
  const double position = std::clamp(s / length, 0.0, 1.0) * static_cast<double>(relative_density.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(position), relative_density.size() - 2);
  const double xi = position - static_cast<double>(i);
  return density * ((1.0 - xi) * relative_density[i] + xi * relative_density[i + 1]);
}

void ChainProperties::validate() const {
  require_positive("length", length);
  require_positive("density", density);
  require_positive("axial stiffness EA", axial_stiffness);
  require_positive("gravity", gravity);
  require_non_negative("bending stiffness EI", bending_stiffness);
  require_non_negative("omega", omega);
  require_non_negative("tip mass", tip_mass);
  if (relative_density.size() == 1) {
    throw InputError("relative density has 1 sample: give none (uniform) or at least 2 (top to free end)");
  }
  for (double d : relative_density) require_positive("relative density", d);
}

void require_uniform(const ChainProperties& chain, const char* solver) {
  if (chain.uniform()) return;
  throw InputError(std::string(solver) + " supports the uniform chain without tip mass only; this chain has " +
                   (chain.relative_density.empty() ? "a tip mass" : "a density varying along it"));
}

ChainProperties dimensionless_chain(double alpha, double axial_stiffness, double bending_stiffness) {
  require_non_negative("alpha", alpha);
  ChainProperties c;
  c.axial_stiffness = axial_stiffness;
  c.bending_stiffness = bending_stiffness;
  c.omega = std::sqrt(alpha);
  return c;
}

}  // namespace helicoseir::chain
