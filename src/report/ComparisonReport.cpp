#include "report/ComparisonReport.hpp"

#include <cmath>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "report/DiagramReport.hpp"
#include "report/ExampleData.hpp"

namespace helicoseir::report {

namespace {

using compare::Quantity;

// The data that can be drawn in the (alpha, y_free) plane: free-end radii, and critical values on the axis,
// each with its relative residual (data - model) / model for the panel below the diagram.
DiagramOverlay data_overlay(const std::vector<compare::Residual>& residuals) {
  std::ostringstream csv;
  csv << "alpha,y_free,alpha_uncertainty,y_uncertainty,relative_residual,relative_uncertainty\n";
  int rows = 0;
  for (const auto& r : residuals) {
    const compare::DataPoint& p = r.data;
    const double u = p.uncertainty.value_or(0.0);
    if (p.quantity == Quantity::YFree) {
      csv << format_number(*p.alpha) << ',' << format_number(p.value) << ",0," << format_number(u);
    } else if (p.quantity == Quantity::AlphaCritical) {
      csv << format_number(p.value) << ",0," << format_number(u) << ",0";
    } else {
      continue;
    }
    csv << ',' << format_number(r.relative.value_or(NAN)) << ',' << format_number(u / std::abs(r.model)) << '\n';
    ++rows;
  }
  if (rows == 0) return {};
  return {{{"comparison_points.csv", csv.str()}},
          {"'comparison_points.csv' using 1:2:3:4 with xyerrorbars pt 5 ps 0.8 lc rgb '#333333' "
           "title 'data (y_{free}, alpha_{critical})'"}};
}

// The diagram with the data above, their relative residuals below on the same alpha axis (the margins are
// fixed so that the axes line up).
output::Figure comparison_figure(const compare::Comparison& c, bool log_alpha) {
  const DiagramOverlay overlay = data_overlay(c.residuals);
  output::Figure f = diagram_figure(c.diagram, log_alpha, "comparison", overlay);
  if (overlay.plots.empty()) return f;
  f.height = 950;
  f.script = "set multiplot\nset lmargin 11\nset rmargin 4\nset origin 0, 0.3\nset size 1, 0.7\n" + f.script +
             "set origin 0, 0\nset size 1, 0.3\nunset title\nunset key\nset xrange [GPVAL_X_MIN:GPVAL_X_MAX]\n"
             "set yrange [*:*]\nset ylabel '(data - model) / model'\nset format y '%g'\n"
             "plot 0 with lines lc rgb 'gray40' notitle, 'comparison_points.csv' using 1:5:6 with yerrorbars "
             "pt 5 ps 0.8 lc rgb '#333333' notitle\nunset multiplot\n";
  return f;
}

std::vector<compare::DataPoint> checked(std::vector<compare::DataPoint> data, const std::string& name) {
  continuation::validate(compare::settings_for(data, name));
  return data;
}

}  // namespace

std::vector<compare::DataPoint> read_checked_data(const std::string& path) {
  return checked(compare::read_data_file(path), path);
}

std::vector<compare::DataPoint> parse_checked_data(std::string_view text, const std::string& name) {
  return checked(compare::parse_data(text, name), name);
}

ComparisonData comparison_data(const std::optional<std::string>& path) {
  if (path) return {*path, read_checked_data(*path)};
  const std::string name(kExampleComparisonName);
  return {name, parse_checked_data(example_comparison_data(), name)};
}

std::vector<std::string> write_comparison(const std::filesystem::path& dir, const compare::Comparison& c,
                                          bool log_alpha) {
  write_file_atomically(dir / "residuals.csv", compare::residuals_csv(c.residuals));
  const std::vector<output::Figure> figures = {comparison_figure(c, log_alpha)};
  std::vector<std::string> written = {"residuals.csv"};
  for (const std::string& name : output::written_files(figures, output::render(dir, figures))) written.push_back(name);
  return written;
}

std::string comparison_summary(const compare::Comparison& c, const std::string& data, const std::string& out,
                               const std::vector<std::string>& written) {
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
  s << "compare: " << c.residuals.size() << " data rows from " << data << "; max |relative residual| "
    << worst_relative << " (line " << line_relative << ")";
  if (line_sigma > 0) s << ", max |residual| / uncertainty " << worst_sigma << " (line " << line_sigma << ")";
  s << "; " << output::wrote_line(out, written) << '\n';
  return s.str();
}

}  // namespace helicoseir::report
