#include "report/RunLimits.hpp"

#include <string>

#include "common/Errors.hpp"
#include "common/Format.hpp"

namespace helicoseir::report {

void check_stiffness(const chain::ChainProperties& c) {
  const double ratio = c.axial_stiffness / (c.density * c.gravity * c.length);
  if (ratio >= kMinStiffnessRatio && ratio <= kMaxStiffnessRatio) return;
  throw InputError("--ea: EA/(mu g l) = " + format_number(ratio, 3) + " (EA = " + format_number(c.axial_stiffness) +
                   " N, mu = " + format_number(c.density) + " kg/m, l = " + format_number(c.length) + " m, g = " +
                   format_number(c.gravity) + " m/s^2) is out of range; valid: EA/(mu g l) from " +
                   kStiffnessRatioRange + " (the paper's steel chain: 1.3e5)");
}

void check_work(const dynamics::ChainSimulationOptions& r) {
  const dynamics::WorkEstimate work = dynamics::estimate_work(r);
  if (work.affordable) return;
  const std::string elements = std::to_string(r.elements);
  throw InputError("--time " + format_number(r.duration) + " s with --elements " + elements + " needs at least " +
                   std::to_string(work.minimal_steps) + " steps (one per " + format_number(r.control.max_step) +
                   " s at the largest) of " + elements + " elements; valid: steps x elements <= " +
                   format_number(0.5 * r.limits.max_element_steps, 3) + ": shorten --time or use fewer --elements");
}

}  // namespace helicoseir::report
