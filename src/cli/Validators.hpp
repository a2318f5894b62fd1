#pragma once
// Validators for every numeric option: the text is read by the one decimal rule of common/DecimalText.hpp
// (also used for data files), and every rejection names the value and the valid range in words a user
// reads once and understands (CLI11's own Range and NonNegativeNumber print "Value abc not in range" or
// DBL_MAX in full; CLI11 prefixes the option's name).
//
// Declare them with ->transform(...), not ->check(...): after the validators CLI11 converts the text
// itself (strtoll with base 0 reads "010" as octal 8 and "0x10" as 16, strtold reads hex too), so the
// validator replaces the accepted text by a canonical decimal spelling of the value it checked, which
// CLI11 then reads back exactly. ->check() would hand the validator a copy and keep the original text.
#include <CLI/CLI.hpp>
#include <charconv>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "common/Errors.hpp"
#include "common/DecimalText.hpp"
#include "common/OptionText.hpp"

namespace helicoseir::cli {

namespace detail {

// A `Number` (long long or double) read by the decimal rule for which `valid(value)` holds; `kind` is "a
// number" or "an integer", `range_text` is shown in the message and `description` in --help.
template <class Number, class Predicate>
CLI::Validator decimal_where(Predicate valid, const std::string& kind, const std::string& range_text,
                             const std::string& description) {
  // Why 1e309 or 1e-320 is out of range although it looks like a number in range.
  const std::string representable =
      std::is_floating_point_v<Number> ? " for a double (magnitudes 2.2e-308 to 1.8e308, or 0)" : "";
  return CLI::Validator(
      [valid, kind, range_text, representable](std::string& text) -> std::string {
        Number value{};
        switch (parse_decimal(text, value)) {
          case ParsedNumber::NotANumber:
            return "'" + text + "' is not " + kind + " in decimal notation; valid: " + range_text;
          case ParsedNumber::OutOfRange: return text + " is out of range" + representable + "; valid: " + range_text;
          case ParsedNumber::Ok: break;
        }
        if (!valid(value)) return out_of_range_text(text, range_text);
        text = canonical_text(value);
        return {};
      },
      description);
}

// A double read by the decimal rule for which `valid(value)` holds; `range_text` is shown in the message and
// in --help.
template <class Predicate>
CLI::Validator number_where(Predicate valid, const std::string& range_text) {
  return decimal_where<double>(valid, "a number", range_text, range_text);
}

}  // namespace detail

// A finite number > bound, >= bound, or in the half-open interval (low, high].
inline CLI::Validator number_above(double bound, const std::string& range_text) {
  return detail::number_where([bound](double v) { return v > bound; }, range_text);
}
inline CLI::Validator number_at_least(double bound, const std::string& range_text) {
  return detail::number_where([bound](double v) { return v >= bound; }, range_text);
}
inline CLI::Validator number_in(double low, double high, const std::string& range_text) {
  return detail::number_where([low, high](double v) { return v > low && v <= high; }, range_text);
}
// A finite number in the closed interval [low, high].
inline CLI::Validator number_from_to(double low, double high, const std::string& range_text) {
  return detail::number_where([low, high](double v) { return v >= low && v <= high; }, range_text);
}

// An integer from `low` to `high` inclusive.
inline CLI::Validator integer_in(long long low, long long high) {
  return detail::decimal_where<long long>([low, high](long long v) { return v >= low && v <= high; },
                                          "an integer", integer_range_text(low, high),
                                          std::to_string(low) + " to " + std::to_string(high));
}

// A range of modes "N" or "N-M" with low <= N <= M <= high (a string option, read by parse_mode_range).
inline CLI::Validator mode_range(int low, int high) {
  return CLI::Validator(
      [low, high](const std::string& text) -> std::string { return mode_range_problem(text, low, high).value_or(""); },
      "N or N-M with " + std::to_string(low) + " <= N <= M <= " + std::to_string(high));
}

inline const CLI::Validator kPositive = number_above(0.0, "> 0");

// --accuracy: the relative accuracy that `what` (a y_free) must reach, else exit 3.
inline void add_accuracy_option(CLI::App* command, double& accuracy, const std::string& what) {
  command->add_option("--accuracy", accuracy, "relative accuracy " + what + " must reach, else exit 3; it matters "
                      "only within about 1e-5 (relative) above alpha_n, where y_free inherits the rounding of alpha "
                      "(default 1e-10)")->transform(number_in(0.0, 1.0, "0 < accuracy <= 1"));
}

// The first and last mode of a --modes text that mode_range() accepted (InputError for any other text).
inline std::pair<int, int> parse_mode_range(const std::string& text) {
  const auto range = parse_integer_range(text);
  if (!range || range->first < 1 || range->second > std::numeric_limits<int>::max()) {
    throw InputError("--modes '" + text + "' is not a valid range: give N or N-M with 1 <= N <= M");
  }
  return {static_cast<int>(range->first), static_cast<int>(range->second)};
}

}  // namespace helicoseir::cli
