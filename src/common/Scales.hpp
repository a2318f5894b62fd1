#pragma once
// Dimensionless form used by every solver: length in units of l, time in sqrt(l/g), force in mu g l.
// alpha = omega^2 l / g. Users may give SI values; this is the one place they are converted.
#include <cmath>

namespace helicoseir {

struct PhysicalScales {
  double length = 1.0;    // l in m
  double gravity = 9.81;  // g in m/s^2

  double alpha_from_omega(double omega) const { return omega * omega * length / gravity; }
  double omega_from_alpha(double alpha) const { return std::sqrt(alpha * gravity / length); }
  double time_scale() const { return std::sqrt(length / gravity); }
};

}  // namespace helicoseir
