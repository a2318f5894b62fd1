#pragma once
// Progress of long runs goes to stderr, only when stderr is a terminal and the user did not ask for
// --quiet, so that results on stdout and in files are never mixed with it.
#include <string>

namespace helicoseir {

class Progress {
 public:
  explicit Progress(bool quiet = false);
  // Overwrites the current progress line.
  void update(const std::string& message) const;
  // Ends the progress line (if any was drawn).
  void finish() const;

 private:
  bool enabled_;
};

}  // namespace helicoseir
