#include "cli/CompareCommand.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/DiagramCommand.hpp"
#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "compare/Comparison.hpp"

namespace helicoseir::cli {

namespace {

using compare::Quantity;

// The data that can be drawn in the (alpha, y_free) plane: free-end radii, and critical values on the axis.
DiagramOverlay data_overlay(const std::vector<compare::DataPoint>& data) {
  std::ostringstream csv;
  csv << "alpha,y_free,alpha_uncertainty,y_uncertainty\n";
  int rows = 0;
  for (const auto& p : data) {
    const double u = p.uncertainty.value_or(0.0);
    if (p.quantity == Quantity::YFree) {
      csv << format_number(*p.alpha) << ',' << format_number(p.value) << ",0," << format_number(u) << '\n';
    } else if (p.quantity == Quantity::AlphaCritical) {
      csv << format_number(p.value) << ",0," << format_number(u) << ",0\n";
    } else {
      continue;
    }
    ++rows;
  }
  if (rows == 0) return {};
  return {{{"comparison_points.csv", csv.str()}},
          {"'comparison_points.csv' using 1:2:3:4 with xyerrorbars pt 5 ps 0.9 lc rgb 'red' "
           "title 'data (y_{free}, alpha_{critical})'"}};
}

std::string summary(const compare::Comparison& c, const CompareOptions& o) {
  double worst_relative = 0.0, worst_sigma = 0.0;
  int line_relative = 0, line_sigma = 0;
  for (const auto& r : c.residuals) {
    if (r.relative && std::abs(*r.relative) >= worst_relative) {
      worst_relative = std::abs(*r.relative);
      line_relative = r.data.line;
    }
    if (r.in_uncertainty && std::abs(*r.in_uncertainty) >= worst_sigma) {
      worst_sigma = std::abs(*r.in_uncertainty);
      line_sigma = r.data.line;
    }
  }
  std::ostringstream s;
  s.precision(3);
  s << "compare: " << c.residuals.size() << " data rows from " << o.data << "; max |relative residual| "
    << worst_relative << " (line " << line_relative << ")";
  if (line_sigma > 0) s << ", max |residual| / uncertainty " << worst_sigma << " (line " << line_sigma << ")";
  s << "; wrote " << o.out << "/{residuals.csv,comparison.png,comparison.svg}\n";
  return s.str();
}

}  // namespace

std::vector<compare::DataPoint> read_checked_data(const std::string& path) {
  std::vector<compare::DataPoint> data = compare::read_data_file(path);
  continuation::validate(compare::settings_for(data, path));
  return data;
}

int run_compare(const CompareOptions& o) {
  const std::vector<compare::DataPoint> data = read_checked_data(o.data);
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const compare::Comparison c = compare::compare(data, o.data, [&](const std::string& m) { progress.update(m); });
  progress.update("writing figures");
  write_file_atomically(std::filesystem::path(o.out) / "residuals.csv", compare::residuals_csv(c.residuals));
  output::render(o.out, diagram_figure(c.diagram, o.log_alpha, "comparison", data_overlay(data)));
  outputs.commit();
  progress.finish();
  std::cout << summary(c, o);
  return 0;
}

void register_compare(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand("compare",
                                 "Compare the model with published or measured points: residuals table and the "
                                 "diagram with the data overlaid");
  cmd->add_option("--data", options->data,
                  "CSV with header source,mode,alpha,quantity,value[,uncertainty]; quantity one of tau_free, "
                  "y_free, x_free, t_top, phi_top_deg, top_tension (at alpha) or alpha_critical (alpha empty)")
      ->required();
  cmd->add_option("--out", options->out, "output folder, created if needed (default .)");
  cmd->add_flag("--log-alpha", options->log_alpha, "logarithmic alpha axis in comparison.png/.svg");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_compare(*options); }; });
}

}  // namespace helicoseir::cli
