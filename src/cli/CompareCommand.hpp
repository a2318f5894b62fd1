#pragma once
// `helicoseir compare --data FILE.csv`: the model against published or measured points (format in
// compare/DataFile.hpp): residuals.csv and the diagram with the data overlaid (comparison.png/.svg).
#include <string>
#include <vector>

#include "compare/DataFile.hpp"

namespace helicoseir::cli {

struct CompareOptions {
  std::string data;
  std::string out = ".";
  bool log_alpha = false;
  bool quiet = false;
};

// The data file read and checked against the model's domain (a mode must exist at its row's alpha):
// InputError naming the file and the line. Cheap, so that callers can run it before any work.
std::vector<compare::DataPoint> read_checked_data(const std::string& path);

// Validates, computes and writes everything; returns the exit code.
int run_compare(const CompareOptions& options);

}  // namespace helicoseir::cli
