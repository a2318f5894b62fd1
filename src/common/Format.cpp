#include "common/Format.hpp"

#include <charconv>
#include <cstdlib>

namespace helicoseir {

// std::to_chars formats as printf's %.*g does, several times faster (shape files hold ~10^5 numbers).
std::string format_number(double value, int digits) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

double round_significant(double value, int digits) {
  return std::strtod(format_number(value, digits).c_str(), nullptr);
}

}  // namespace helicoseir
