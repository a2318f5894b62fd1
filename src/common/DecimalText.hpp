#pragma once
// The one rule for numbers read from text, on the command line (every numeric option) and in data files
// (`compare --data`): decimal notation only. An optional sign (+ or -), decimal digits and, for real
// numbers, an optional fraction and exponent; leading zeros are decimal (010 is 10). Nothing else: no
// spaces, no hex (0x10), no inf or nan, no empty text. A real number must be a normal double: an
// overflowing (1e309) or subnormal (1e-320) magnitude is out of range rather than silently rounded to
// infinity, to zero or to a value with fewer significant digits than written. It lives in common because
// the data files and the command line must read numbers the same way.
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>

namespace helicoseir {

enum class ParsedNumber { Ok, NotANumber, OutOfRange };

// The whole of `text` as a `Number` (an integer or floating-point type) under the rule above; `value` is
// set only when the result is Ok.
template <class Number>
ParsedNumber parse_decimal(std::string_view text, Number& value) {
  // from_chars reads no '+' (and no other base, spaces or prefixes): strip one before an unsigned number.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  const char* const last = text.data() + text.size();
  Number parsed{};
  const auto [end, ec] = std::from_chars(text.data(), last, parsed);
  if (text.empty() || end != last) return ParsedNumber::NotANumber;
  if (ec == std::errc::result_out_of_range) return ParsedNumber::OutOfRange;
  if (ec != std::errc()) return ParsedNumber::NotANumber;
  if constexpr (std::is_floating_point_v<Number>) {
    if (!std::isfinite(parsed)) return ParsedNumber::NotANumber;  // "inf", "nan"
    if (std::fpclassify(parsed) == FP_SUBNORMAL) return ParsedNumber::OutOfRange;
  }
  value = parsed;
  return ParsedNumber::Ok;
}

// "N" or "N-M" with N <= M, both integers under the rule above (no bounds on N); nullopt otherwise.
inline std::optional<std::pair<long long, long long>> parse_integer_range(std::string_view text) {
  const auto dash = text.find('-', 1);  // a leading '-' is the sign of N
  long long first = 0, last = 0;
  if (parse_decimal(text.substr(0, dash), first) != ParsedNumber::Ok) return std::nullopt;
  if (dash == std::string_view::npos) return std::pair{first, first};
  if (parse_decimal(text.substr(dash + 1), last) != ParsedNumber::Ok || last < first) return std::nullopt;
  return std::pair{first, last};
}

// `value` written so that a C conversion (strtoll, strtold) reads back exactly `value`: integers in plain
// decimal; doubles with 17 significant digits, which lie closer to the double than half its ulp by more
// than a long double's precision, so that strtold and the cast to double return it unchanged.
template <class Number>
std::string canonical_text(Number value) {
  if constexpr (std::is_floating_point_v<Number>) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific, 16).ptr;
    return std::string(buffer, end);
  } else {
    return std::to_string(value);
  }
}

}  // namespace helicoseir
