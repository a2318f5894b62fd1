#pragma once
// One rule for a requested mode that does not exist at the largest alpha of a diagram or sweep: modes
// born above alpha-max are skipped with a note; only when none of the requested modes exists is it bad
// input (exit 2). The command line and the Python module share it.
#include <string>

namespace helicoseir::report {

struct ExistingModes {
  int first = 1;
  int last = 1;          // the modes first..last exist at alpha-max
  int requested_last = 1;  // > last: the modes last + 1 .. requested_last are skipped
  // "mode 5 is born at alpha_5 = 55.73 > alpha-max = 50: skipped" (one sentence for every skipped mode),
  // empty when none is.
  std::string skipped_note(double alpha_max) const;
};

// The modes first..last (a valid range) that exist at alpha_max; InputError naming alpha-max, its value and
// the range in which the first requested mode exists when none does.
ExistingModes existing_modes(int first, int last, double alpha_max);

}  // namespace helicoseir::report
