#pragma once
#include <optional>
#include <string>

namespace helicoseir::cli {

struct ReproduceOptions {
  std::string out = "results";
  std::optional<std::string> data;  // comparison data; none: the shipped example (compiled in)
  bool quiet = false;
};

// The paper end to end into one folder, with report.md linking every table and figure.
int run_reproduce(const ReproduceOptions& options);

}  // namespace helicoseir::cli
