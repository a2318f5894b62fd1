#include "report/DiagramReport.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "common/Format.hpp"
#include "shooting/NormalForm.hpp"

namespace helicoseir::report {

namespace {

using continuation::BifurcationDiagram;
using continuation::SpecialType;

std::string quantities(const shooting::Equilibrium& e) {
  return format_number(e.alpha) + ',' + format_number(e.tau_free) + ',' + format_number(e.y_free);
}

// One labelled point's shape: its mode and its data rows in shapes.csv (0 = the first after the header).
struct ShapeCurve {
  int mode;
  std::size_t first_row;
  std::size_t last_row;
};

// The shapes of the labelled points in the row order of shapes_csv, grouped by labelled alpha in
// ascending order. Plotting a row range (`every`) instead of filtering every row of the file by alpha
// and mode draws the same figure several times faster.
std::map<double, std::vector<ShapeCurve>> labelled_shapes(const BifurcationDiagram& d) {
  std::map<double, std::vector<ShapeCurve>> panels;
  std::size_t row = 0;
  for (const auto& p : d.special_points) {
    if (p.type != SpecialType::Label || p.equilibrium.shape.empty()) continue;
    const std::size_t rows = p.equilibrium.shape.size();
    panels[p.equilibrium.alpha].push_back({p.mode, row, row + rows - 1});
    row += rows;
  }
  return panels;
}

}  // namespace

std::string branches_csv(const BifurcationDiagram& d) {
  std::ostringstream out;
  out << "mode,alpha,tau_free,y_free,x_free,t_top,phi_top_deg,top_tension,step,newton_iterations\n";
  for (const auto& b : d.branches) {
    for (const auto& p : b.points) {
      const shooting::Equilibrium& e = p.equilibrium;
      out << b.mode << ',' << quantities(e) << ',' << format_number(e.x_free) << ',' << format_number(e.t_top)
          << ',' << format_number(e.phi_top_deg) << ',' << format_number(e.top_tension) << ','
          << format_number(p.step) << ',' << p.newton_iterations << '\n';
    }
  }
  return out.str();
}

std::string special_points_csv(const BifurcationDiagram& d) {
  std::ostringstream out;
  out << "type,mode,alpha,tau_free,y_free,t_top,phi_top_deg\n";
  for (const auto& p : d.special_points) {
    out << continuation::type_code(p.type) << ',' << p.mode << ',' << quantities(p.equilibrium) << ','
        << format_number(p.equilibrium.t_top) << ',' << format_number(p.equilibrium.phi_top_deg) << '\n';
  }
  return out.str();
}

std::string shapes_csv(const BifurcationDiagram& d) {
  std::ostringstream out;
  out << "alpha,mode,s,x,y\n";
  for (const auto& p : d.special_points) {
    if (p.type != SpecialType::Label) continue;
    for (const auto& q : p.equilibrium.shape) {
      out << format_number(p.equilibrium.alpha) << ',' << p.mode << ',' << format_number(q.s) << ','
          << format_number(q.x) << ',' << format_number(q.y) << '\n';
    }
  }
  return out.str();
}

output::Figure diagram_figure(const BifurcationDiagram& d, bool log_alpha, const std::string& name,
                              const DiagramOverlay& overlay) {
  std::ostringstream gp;
  gp << "set title 'Bifurcation diagram of the planar helicoseir'\n"
        "set xlabel 'alpha = omega^2 l / g (dimensionless)'\n"
        "set ylabel 'y_{free} / l (free-end radius, dimensionless)'\n"
        "set key outside bottom center horizontal maxcols 4 samplen 2.5\n"
        "set yrange [-0.05:1.05]\n";
  if (log_alpha) gp << "set logscale x\n";
  gp << "plot 'branches.csv' using 2:(column(1) == 0 ? $4 : NaN) with lines lw 2 lc rgb 'black' "
        "title 'vertical state'";
  for (std::size_t i = 1; i < d.branches.size(); ++i) {
    const int n = d.branches[i].mode;
    gp << ", \\\n  'branches.csv' using 2:(column(1) == " << n << " ? $4 : NaN) with lines lw 2 lt " << n
       << " title 'mode " << n << "'";
  }
  gp << ", \\\n  'special_points.csv' using 3:(strcol(1) eq 'BP' ? $5 : NaN) with points pt 7 ps 1.2 "
        "lc rgb 'black' title 'branch points (BP)'"
        ", \\\n  'special_points.csv' using 3:(strcol(1) eq 'UZ' ? $5 : NaN) with points pt 6 ps 1.2 "
        "lc rgb '#444444' title 'labelled points (UZ)'";
  const auto is_fold = [](const continuation::DiagramSpecialPoint& p) { return p.type == SpecialType::Fold; };
  if (std::any_of(d.special_points.begin(), d.special_points.end(), is_fold)) {
    gp << ", \\\n  'special_points.csv' using 3:(strcol(1) eq 'LP' ? $5 : NaN) with points pt 9 ps 1.5 "
          "lc rgb 'red' title 'folds (LP)'";
  }
  for (const std::string& plot : overlay.plots) gp << ", \\\n  " << plot;
  gp << '\n';
  output::Figure f{name, gp.str(), {{"branches.csv", branches_csv(d)}, {"special_points.csv", special_points_csv(d)}}};
  f.data.insert(f.data.end(), overlay.data.begin(), overlay.data.end());
  return f;
}

output::Figure shapes_figure(const BifurcationDiagram& d) {
  const auto panels = labelled_shapes(d);
  const int count = std::max<int>(1, static_cast<int>(panels.size()));
  const int columns = std::min(count, 3);
  const int rows = (count + columns - 1) / columns;
  std::ostringstream gp;
  gp << "set multiplot layout " << rows << "," << columns
     << " title 'Chain shapes at the labelled points (x down, y across)'\n"
        "set xlabel 'y / l (distance from the axis)'\n"
        "set ylabel 'x / l (depth below the top)'\n"
        "set size ratio -1\n"
        "set xrange [-1.05:1.05]\n"
        "set yrange [1.05:-0.05]\n"
        "set key bottom left font ',9'\n";
  for (const auto& [alpha, curves] : panels) {
    gp << "set title 'alpha = " << format_number(alpha) << "'\nplot ";
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const ShapeCurve& c = curves[i];
      gp << (i ? ", \\\n  " : "") << "'shapes.csv' every ::" << c.first_row << "::" << c.last_row
         << " using 5:4 with lines lw 2 lt " << c.mode << " title 'mode " << c.mode << "'";
    }
    gp << '\n';
  }
  gp << "unset multiplot\n";
  output::Figure f{"shapes", gp.str(), {{"shapes.csv", shapes_csv(d)}}};
  f.width = 460 * columns;
  f.height = 330 * rows + 40;
  return f;
}

DiagramOverlay onset_overlay(const BifurcationDiagram& d) {
  constexpr int kSamples = 41;
  std::ostringstream csv;
  csv << "mode,alpha,y_free_law\n";
  DiagramOverlay overlay;
  const double alpha_max = d.branches.front().points.back().equilibrium.alpha;
  for (std::size_t i = 1; i < d.branches.size(); ++i) {
    const int n = d.branches[i].mode;
    const double alpha_n = d.branches[i].points.front().equilibrium.alpha;
    const shooting::PitchforkCoefficients law = shooting::pitchfork_coefficients(n);
    const double reach = std::min(0.1 / std::abs(law.onset_correction), alpha_max - alpha_n);
    for (int k = 0; k < kSamples; ++k) {
      const double t = static_cast<double>(k) / (kSamples - 1);
      const double distance = reach * t * t;  // dense near alpha_n, where the curve is steep
      csv << n << ',' << format_number(alpha_n + distance) << ','
          << format_number(law.onset_coefficient * std::sqrt(distance) * (1.0 + law.onset_correction * distance))
          << '\n';
    }
    overlay.plots.push_back("'onset_law.csv' using 2:(column(1) == " + std::to_string(n) +
                            " ? $3 : NaN) with lines dt 2 lw 2 lc rgb 'black' " +
                            (i == 1 ? "title 'onset law c_n sqrt(d)(1 + d_n d)'" : "notitle"));
  }
  overlay.data.push_back({"onset_law.csv", csv.str()});
  return overlay;
}

std::vector<std::string> write_diagram(const std::filesystem::path& dir, const BifurcationDiagram& d,
                                       const DiagramFiles& files) {
  std::vector<output::Figure> figures{
      diagram_figure(d, files.log_alpha, "diagram", files.onset ? onset_overlay(d) : DiagramOverlay{})};
  if (files.shapes) figures.push_back(shapes_figure(d));
  return output::written_files(figures, output::render(dir, figures));
}

std::string diagram_summary(const BifurcationDiagram& d, double seconds, const std::string& out,
                            const std::vector<std::string>& written) {
  std::map<SpecialType, int> count;
  for (const auto& p : d.special_points) ++count[p.type];
  std::ostringstream s;
  s.precision(3);
  s << "diagram: " << d.branches.size() << " branches (vertical state and " << d.branches.size() - 1
    << (d.branches.size() == 2 ? " mode), " : " modes), ") << d.point_count() << " points, "
    << count[SpecialType::BranchPoint] << " BP, " << count[SpecialType::Fold] << " LP, " << count[SpecialType::Label]
    << " UZ in " << seconds << " s; " << output::wrote_line(out, written) << '\n';
  return s.str();
}

}  // namespace helicoseir::report
