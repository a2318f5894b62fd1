#include "output/Quoting.hpp"

#include "common/Errors.hpp"

namespace helicoseir::output {

namespace {

std::string single_quoted(const std::string& text, const std::string& quote_inside) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? quote_inside : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::string shell_quoted(const std::string& text) { return single_quoted(text, "'\\''"); }

std::string gnuplot_quoted(const std::string& text) {
  if (text.find_first_of("\n\r") != std::string::npos) {
    throw InputError("'" + text + "' cannot be written into a gnuplot script: it contains a line break");
  }
  return single_quoted(text, "''");
}

}  // namespace helicoseir::output
