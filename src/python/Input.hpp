#pragma once
// The checks of the command line's options applied to the same values given as keywords: the same valid
// ranges and the same message, which names the option as the command line spells it ("--alpha: 0 is out
// of range; valid: 0 < alpha <= 1e4"), so that a message is one text whichever way the value came.
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <utility>

#include "common/Scales.hpp"
#include "common/Stiffness.hpp"

namespace helicoseir::python {

// InputError "<option>: <value> is out of range; valid: <range_text>" unless valid.
void require_in_range(bool valid, const std::string& option, double value, const std::string& range_text);
// (low, high], > bound, >= bound, [low, high] for a number; [low, high] for an integer.
double number_in(const std::string& option, double value, double low, double high, const std::string& range_text);
double number_above(const std::string& option, double value, double bound, const std::string& range_text);
double number_at_least(const std::string& option, double value, double bound, const std::string& range_text);
double number_from_to(const std::string& option, double value, double low, double high, const std::string& range_text);
int integer_in(const std::string& option, long long value, long long low, long long high);
// length and gravity, each > 0.
PhysicalScales scales(double length, double gravity);
// The given ones of ea (> 0), ei (>= 0) and density (> 0), as --ea, --ei and --density check them.
void check_stiffness_keywords(const StiffnessInput& stiffness);
// alpha (0 < alpha <= 1e4) or omega (> 0, rad/s) with the scales, exactly one of them.
double rotation_alpha(const std::optional<double>& alpha, const std::optional<double>& omega,
                      const PhysicalScales& scales);
// A range of modes as `--modes` takes it: an int N, a pair (N, M) or the text "N" or "N-M", low <= N <= M <= high.
std::pair<int, int> mode_range(const pybind11::object& modes, int low, int high);

}  // namespace helicoseir::python
