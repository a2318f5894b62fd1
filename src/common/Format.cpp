#include "common/Format.hpp"

#include <cstdio>
#include <cstdlib>

namespace helicoseir {

std::string format_number(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

double round_significant(double value, int digits) {
  return std::strtod(format_number(value, digits).c_str(), nullptr);
}

}  // namespace helicoseir
