#pragma once
// `helicoseir stability`: the modal stability of one equilibrium (ANCF statics + lowest eigenvalues), or a
// sweep over the branches of a mode range with stability.csv, the diagram with stable parts solid and
// unstable parts dashed, the eigenvalues against alpha, the unstable eigenvectors of the paper's two cases
// and report.md (built in report/StabilityReport).
#include <optional>
#include <string>

#include "ancf/StabilitySweep.hpp"
#include "cli/PhysicalInput.hpp"

namespace helicoseir::cli {

struct StabilityOptions {
  PhysicalInput input;               // single point: --alpha or --omega
  std::optional<int> mode;           // single point: 0 = the vertical state
  std::string modes;                 // sweep: "N" or "N-M" (the vertical state is always included)
  double alpha_max = 50.0;
  std::optional<double> omega_max;   // sweep: alpha_max in rad/s, with the scales of `input`
  int points = 50;
  std::optional<int> elements;       // default: report::default_elements(the largest alpha asked for)
  double ea = 1e6;                   // EA / (mu g l), or EA in N with --density
  double ei = 0.0;                   // EI / (mu g l^3), or EI in N m^2 with --density
  std::optional<double> density;     // mu in kg/m: makes --ea and --ei SI
  int eigenvalues = 6;
  double accuracy = ancf::seed_shooting_options().accuracy;  // of the shooting seed's y_free
  bool pointwise_strain = false;     // the locking-prone plain Green strain, for comparison
  bool json = false;
  std::string out = ".";
  bool quiet = false;
};

// Validates, computes, prints or writes; returns the exit code.
int run_stability(const StabilityOptions& options);

}  // namespace helicoseir::cli
