#include "python/Input.hpp"

#include "common/Errors.hpp"
#include "common/Limits.hpp"
#include "common/OptionText.hpp"
#include "common/RotationRate.hpp"

namespace helicoseir::python {

namespace py = pybind11;

void require_in_range(bool valid, const std::string& option, double value, const std::string& range_text) {
  if (!valid) throw InputError(option + ": " + out_of_range_text(shortest_text(value), range_text));
}

double number_in(const std::string& option, double value, double low, double high, const std::string& range_text) {
  require_in_range(value > low && value <= high, option, value, range_text);
  return value;
}

double number_above(const std::string& option, double value, double bound, const std::string& range_text) {
  require_in_range(value > bound, option, value, range_text);
  return value;
}

double number_at_least(const std::string& option, double value, double bound, const std::string& range_text) {
  require_in_range(value >= bound, option, value, range_text);
  return value;
}

double number_from_to(const std::string& option, double value, double low, double high, const std::string& range_text) {
  require_in_range(value >= low && value <= high, option, value, range_text);
  return value;
}

int integer_in(const std::string& option, long long value, long long low, long long high) {
  if (value < low || value > high) {
    throw InputError(option + ": " + out_of_range_text(std::to_string(value), integer_range_text(low, high)));
  }
  return static_cast<int>(value);
}

void check_stiffness_keywords(const StiffnessInput& stiffness) {
  if (stiffness.ea) number_above("--ea", *stiffness.ea, 0.0, "> 0");
  if (stiffness.ei) number_at_least("--ei", *stiffness.ei, 0.0, ">= 0");
  if (stiffness.density) number_above("--density", *stiffness.density, 0.0, "> 0");
}

PhysicalScales scales(double length, double gravity) {
  return {.length = number_above("--length", length, 0.0, "> 0"),
          .gravity = number_above("--gravity", gravity, 0.0, "> 0")};
}

double rotation_alpha(const std::optional<double>& alpha, const std::optional<double>& omega,
                      const PhysicalScales& scales) {
  if (alpha && omega) throw InputError("--alpha excludes --omega");
  if (alpha) number_in("--alpha", *alpha, 0.0, kMaxAlpha, "0 < alpha <= 1e4");
  if (omega) number_above("--omega", *omega, 0.0, "> 0");
  return resolved_alpha(alpha, omega, scales);
}

std::pair<int, int> mode_range(const py::object& modes, int low, int high) {
  std::string text;
  if (py::isinstance<py::str>(modes)) {
    text = modes.cast<std::string>();
  } else if (py::isinstance<py::int_>(modes)) {
    text = std::to_string(modes.cast<long long>());
  } else {
    const auto [first, last] = modes.cast<std::pair<long long, long long>>();
    text = std::to_string(first) + "-" + std::to_string(last);
  }
  if (const auto problem = mode_range_problem(text, low, high)) throw InputError("--modes: " + *problem);
  const auto range = parse_integer_range(text);
  return {static_cast<int>(range->first), static_cast<int>(range->second)};
}

}  // namespace helicoseir::python
