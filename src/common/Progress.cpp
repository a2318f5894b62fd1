#include "common/Progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace helicoseir {

Progress::Progress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO)) {}

void Progress::update(const std::string& message) const {
  if (enabled_) std::fprintf(stderr, "\r\033[K%s", message.c_str());
}

void Progress::finish() const {
  if (enabled_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace helicoseir
