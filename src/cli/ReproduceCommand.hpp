#pragma once
#include <string>

namespace helicoseir::cli {

struct ReproduceOptions {
  std::string out = "results";
  std::string data = HELICOSEIR_EXAMPLE_DATA;  // comparison data
  bool quiet = false;
};

// The paper end to end into one folder, with report.md linking every table and figure.
int run_reproduce(const ReproduceOptions& options);

}  // namespace helicoseir::cli
