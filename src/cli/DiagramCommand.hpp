#pragma once
// `helicoseir diagram`: the bifurcation diagram (vertical state, branch points, the branches of the
// requested modes, labelled points) as CSV tables and figures. The pieces are exposed for `compare` and
// `reproduce`.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/PhysicalInput.hpp"
#include "shooting/ShootingSolver.hpp"
#include "continuation/BifurcationDiagram.hpp"
#include "output/Figure.hpp"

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

// "N" or "N-M" with 1 <= N <= M; InputError otherwise.
std::pair<int, int> parse_mode_range(const std::string& text);

// Validates, computes and writes everything; returns the exit code.
int run_diagram(const DiagramOptions& options);

// branches.csv: mode,alpha,tau_free,y_free,x_free,t_top,phi_top_deg,top_tension,step,newton_iterations
std::string branches_csv(const continuation::BifurcationDiagram& d);
// special_points.csv: type,mode,alpha,tau_free,y_free,t_top,phi_top_deg
std::string special_points_csv(const continuation::BifurcationDiagram& d);

// Extra data drawn over the diagram: files written beside it and gnuplot plot clauses.
struct DiagramOverlay {
  std::vector<output::DataFile> data;
  std::vector<std::string> plots;
};

// y_free against alpha, one curve per mode, branch and labelled points marked. The figure carries
// branches.csv and special_points.csv as its data.
output::Figure diagram_figure(const continuation::BifurcationDiagram& d, bool log_alpha, const std::string& name,
                              const DiagramOverlay& overlay = {});
// The chain shapes at the labelled points, one panel per labelled alpha (data: shapes.csv).
output::Figure shapes_figure(const continuation::BifurcationDiagram& d);

}  // namespace helicoseir::cli
