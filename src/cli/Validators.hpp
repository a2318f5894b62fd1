#pragma once
// Validators whose messages name the value and the valid range in words a user reads once and understands
// (CLI11's own Range and NonNegativeNumber print "Value abc not in range" or DBL_MAX in full).
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <string>

namespace helicoseir::cli {

namespace detail {

// The whole of `text` as a finite double ("1x", "inf", "nan" and "" are not).
inline bool parse_finite(const std::string& text, double& value) {
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(value);
}

// The whole of `text` as a decimal integer ("1.5", "1e3" and "" are not).
inline bool parse_integer(const std::string& text, long long& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

// A finite number for which `valid(value)` holds; `range_text` is shown in --help and in the message.
template <class Predicate>
CLI::Validator number_where(Predicate valid, const std::string& range_text) {
  return CLI::Validator(
      [valid, range_text](std::string& text) -> std::string {
        double value = 0.0;
        if (!parse_finite(text, value)) return "'" + text + "' is not a number; valid: " + range_text;
        if (!valid(value)) return text + " is out of range; valid: " + range_text;
        return {};
      },
      range_text);
}

}  // namespace detail

// A finite number strictly greater than `bound`.
inline CLI::Validator number_above(double bound, const std::string& range_text) {
  return detail::number_where([bound](double v) { return v > bound; }, range_text);
}

// A finite number greater than or equal to `bound`.
inline CLI::Validator number_at_least(double bound, const std::string& range_text) {
  return detail::number_where([bound](double v) { return v >= bound; }, range_text);
}

// A finite number in the half-open interval (low, high].
inline CLI::Validator number_in(double low, double high, const std::string& range_text) {
  return detail::number_where([low, high](double v) { return v > low && v <= high; }, range_text);
}

// An integer from `low` to `high` inclusive.
inline CLI::Validator integer_in(long long low, long long high) {
  const std::string bounds = std::to_string(low) + " to " + std::to_string(high);
  const std::string range_text = "an integer from " + bounds;
  return CLI::Validator(
      [low, high, range_text](std::string& text) -> std::string {
        long long value = 0;
        if (!detail::parse_integer(text, value)) return "'" + text + "' is not an integer; valid: " + range_text;
        if (value < low || value > high) return text + " is out of range; valid: " + range_text;
        return {};
      },
      bounds);
}

inline const CLI::Validator kPositive = number_above(0.0, "> 0");

}  // namespace helicoseir::cli
