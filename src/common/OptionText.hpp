#pragma once
// How a value outside its valid range is refused, in words shared by the command line's options
// (cli/Validators.hpp, where CLI11 puts the option's name in front) and the Python module's keywords, so
// that both say the same thing about the same value.
#include <charconv>
#include <optional>
#include <string>
#include <string_view>

#include "common/DecimalText.hpp"

namespace helicoseir {

// "<text> is out of range; valid: <range_text>".
inline std::string out_of_range_text(std::string_view text, std::string_view range_text) {
  return std::string(text) + " is out of range; valid: " + std::string(range_text);
}

// --damping of `stability --3d` and the Python module's damping: gamma of D = gamma M, from 0 to kMaxDamping.
inline constexpr double kMaxDamping = 1000.0;
inline constexpr const char* kDampingRangeText = "0 to 1000 (sqrt(g/l), or 1/s with --omega or --omega-max)";

// "an integer from <low> to <high>".
inline std::string integer_range_text(long long low, long long high) {
  return "an integer from " + std::to_string(low) + " to " + std::to_string(high);
}

// The shortest decimal text that reads back as `value` (0 as "0", 20000 as "20000"): how a value given
// from a program, not typed, appears in a message.
inline std::string shortest_text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

// Why `text` is not a range of modes "N" or "N-M" with low <= N <= M <= high; nullopt when it is one.
inline std::optional<std::string> mode_range_problem(std::string_view text, int low, int high) {
  const std::string range_text =
      "N or N-M with " + std::to_string(low) + " <= N <= M <= " + std::to_string(high);
  const auto range = parse_integer_range(text);
  if (!range) return "'" + std::string(text) + "' is not a range of modes; valid: " + range_text;
  if (range->first < low || range->second > high) return out_of_range_text(text, range_text);
  return std::nullopt;
}

}  // namespace helicoseir
