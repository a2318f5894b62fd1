#pragma once
#include <string>

namespace helicoseir::cli {

struct ReproduceOptions {
  std::string out = "results";
  bool quiet = false;
};

// The paper end to end into one folder, with report.md linking every table and figure.
int run_reproduce(const ReproduceOptions& options);

}  // namespace helicoseir::cli
