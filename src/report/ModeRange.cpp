#include "report/ModeRange.hpp"

#include <algorithm>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::report {

std::string ExistingModes::skipped_note(double alpha_max) const {
  if (last >= requested_last) return "";
  const shooting::ContinuumReference continuum;
  const std::string skipped = last + 1 == requested_last ? "mode " + std::to_string(requested_last)
                                                         : "modes " + std::to_string(last + 1) + "-" +
                                                               std::to_string(requested_last);
  return skipped + (last + 1 == requested_last ? " is" : " are") + " born above alpha-max = " +
         format_number(alpha_max) + " (alpha_" + std::to_string(last + 1) + " = " +
         format_number(continuum.critical_alpha(last + 1), 6) + "): skipped";
}

ExistingModes existing_modes(int first, int last, double alpha_max) {
  const shooting::ContinuumReference continuum;
  std::string range = std::to_string(first);
  if (last > first) range.append("-").append(std::to_string(last));
  if (!continuum.mode_exists(first, alpha_max)) {
    throw InputError("alpha-max = " + format_number(alpha_max) + " is out of range: mode " + std::to_string(first) +
                     " needs alpha-max in (alpha_" + std::to_string(first) + " = " +
                     format_number(continuum.critical_alpha(first)) + ", " + format_number(kMaxAlpha) +
                     "] (a mode born above alpha-max is skipped, but none of --modes " + range + " is born below it)");
  }
  return {first, std::min(last, continuum.modes_at(alpha_max)), last};
}

}  // namespace helicoseir::report
