#pragma once
// The one rule for numbers read from text, on the command line (every numeric option) and in data files
// (`compare --data`): decimal notation only. An optional sign (+ or -), decimal digits and, for real
// numbers, an optional fraction and exponent; leading zeros are decimal (010 is 10). Nothing else: no
// spaces, no hex (0x10), no inf or nan, no empty text. A real number must be a normal double: an
// overflowing (1e309) or subnormal (1e-320) magnitude is out of range rather than silently rounded to
// infinity, to zero or to a value with fewer significant digits than written. It lives here, beside the
// data file reader, because the command line links the library and must read numbers the same way.
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <type_traits>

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

}  // namespace helicoseir
