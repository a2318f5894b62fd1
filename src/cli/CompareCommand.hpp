#pragma once
// `helicoseir compare --data FILE.csv`: the model against published or measured points (format in
// compare/DataFile.hpp): residuals.csv and the diagram with the data overlaid (report/ComparisonReport.hpp).
#include <string>

#include "report/ComparisonReport.hpp"

namespace helicoseir::cli {

struct CompareOptions {
  std::string data;
  std::string out = ".";
  bool log_alpha = false;
  bool quiet = false;
};

using report::read_checked_data;

// Validates, computes and writes everything; returns the exit code.
int run_compare(const CompareOptions& options);

}  // namespace helicoseir::cli
