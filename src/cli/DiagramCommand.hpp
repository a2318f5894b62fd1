#pragma once
// `helicoseir diagram`: the bifurcation diagram (vertical state, branch points, the branches of the
// requested modes, labelled points) as CSV tables and figures (report/DiagramReport.hpp).
#include <optional>
#include <string>
#include <vector>

#include "cli/PhysicalInput.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::cli {

struct DiagramOptions {
  std::string modes = "1-5";   // "N" or "N-M"
  double alpha_max = 200.0;
  std::vector<double> at;      // labelled alpha values
  // SI forms of alpha_max and at in rad/s, converted with the scales of `input` (--length, --gravity).
  std::optional<double> omega_max;
  std::vector<double> at_omega;
  PhysicalInput input;
  bool log_alpha = false;
  double accuracy = shooting::ShootingOptions{}.accuracy;  // of labels' y_free right above alpha_n
  std::string out = ".";
  bool quiet = false;
};

// Validates, computes and writes everything; returns the exit code.
int run_diagram(const DiagramOptions& options);

}  // namespace helicoseir::cli
