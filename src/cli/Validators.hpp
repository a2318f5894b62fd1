#pragma once
// Validators whose messages name the value and the valid range in words a user reads once and understands.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace helicoseir::cli {

// A finite number strictly greater than `bound`.
inline CLI::Validator number_above(double bound, const std::string& range_text) {
  return CLI::Validator(
      [bound, range_text](std::string& text) -> std::string {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number; valid: " + range_text;
        }
        if (used != text.size() || !std::isfinite(value)) return "'" + text + "' is not a number; valid: " + range_text;
        if (!(value > bound)) return text + " is out of range; valid: " + range_text;
        return {};
      },
      range_text);
}

inline const CLI::Validator kPositive = number_above(0.0, "> 0");

}  // namespace helicoseir::cli
