#pragma once
// The rotation rate as a user gives it: dimensionless alpha, or omega in rad/s with the scales l and g.
// Shared by the command line (--alpha, --omega) and the Python module (alpha=, omega=), with one wording.
#include <optional>
#include <string>

#include "common/Scales.hpp"

namespace helicoseir {

// alpha = omega^2 l / g for the SI rate `omega` given as `option`; InputError naming the option, the value
// and the valid omega range when alpha > kMaxAlpha.
double alpha_from_si(const PhysicalScales& scales, const std::string& option, double omega);

// alpha as given, or from omega; InputError when neither is given or alpha > kMaxAlpha.
double resolved_alpha(const std::optional<double>& alpha, const std::optional<double>& omega,
                      const PhysicalScales& scales);

}  // namespace helicoseir
