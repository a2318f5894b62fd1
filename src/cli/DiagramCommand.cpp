#include "cli/DiagramCommand.hpp"

#include <chrono>
#include <limits>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir::cli {

namespace {

using continuation::BifurcationDiagram;
using continuation::SpecialType;

std::string quantities(const shooting::Equilibrium& e) {
  return format_number(e.alpha) + ',' + format_number(e.tau_free) + ',' + format_number(e.y_free);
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

std::string summary(const BifurcationDiagram& d, double seconds, const std::string& out, bool shapes, bool drawn) {
  std::map<SpecialType, int> count;
  for (const auto& p : d.special_points) ++count[p.type];
  std::ostringstream s;
  s.precision(3);
  s << "diagram: " << d.branches.size() << " branches (vertical state and " << d.branches.size() - 1
    << (d.branches.size() == 2 ? " mode), " : " modes), ") << d.point_count() << " points, "
    << count[SpecialType::BranchPoint] << " BP, " << count[SpecialType::Fold] << " LP, " << count[SpecialType::Label]
    << " UZ in " << seconds << " s; wrote " << out << "/{branches.csv,special_points.csv"
    << (drawn ? ",diagram.png,diagram.svg" : ",diagram.gp")
    << (shapes ? (drawn ? ",shapes.png,shapes.svg" : ",shapes.csv,shapes.gp") : "") << "}\n";
  return s.str();
}

// validate() speaks of alpha; with rad/s input, also say how the alpha values were obtained.
void validate_settings(const continuation::DiagramSettings& settings, const DiagramOptions& o) {
  try {
    continuation::validate(settings);
  } catch (const InputError& e) {
    if (!o.omega_max && o.at_omega.empty()) throw;
    throw InputError(std::string(e.what()) + " (alpha = omega^2 l / g from the rad/s input, l = " +
                     format_number(o.input.scales.length) + " m, g = " + format_number(o.input.scales.gravity) +
                     " m/s^2)");
  }
}

}  // namespace

std::pair<int, int> parse_mode_range(const std::string& text) {
  const auto range = detail::parse_integer_range(text);
  if (!range || range->first < 1 || range->second > std::numeric_limits<int>::max()) {
    throw InputError("--modes '" + text + "' is not a valid range: give N or N-M with 1 <= N <= M");
  }
  return {static_cast<int>(range->first), static_cast<int>(range->second)};
}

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

output::Figure diagram_figure(const BifurcationDiagram& d, bool log_alpha, const std::string& name,
                              const DiagramOverlay& overlay) {
  std::ostringstream gp;
  gp << "set title 'Bifurcation diagram of the planar helicoseir'\n"
        "set xlabel 'alpha = omega^2 l / g (dimensionless)'\n"
        "set ylabel 'y_{free} / l (free-end radius, dimensionless)'\n"
        "set key outside right top\n"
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
  for (const auto& p : d.special_points) {
    if (p.type == SpecialType::Fold) {
      gp << ", \\\n  'special_points.csv' using 3:(strcol(1) eq 'LP' ? $5 : NaN) with points pt 9 ps 1.5 "
            "lc rgb 'red' title 'folds (LP)'";
      break;
    }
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

int run_diagram(const DiagramOptions& o) {
  const auto [first, last] = parse_mode_range(o.modes);
  continuation::DiagramSettings settings;
  settings.first_mode = first;
  settings.last_mode = last;
  settings.alpha_max = o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max) : o.alpha_max;
  settings.labels = o.at;
  settings.shooting.accuracy = o.accuracy;
  for (const double omega : o.at_omega) settings.labels.push_back(o.input.alpha_from_si("--at-omega", omega));
  validate_settings(settings, o);
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const auto start = std::chrono::steady_clock::now();
  const BifurcationDiagram d =
      continuation::compute_diagram(settings, [&](const std::string& message) { progress.update(message); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.update("writing figures");
  const bool labelled = !settings.labels.empty();  // from --at or --at-omega
  std::vector<output::Figure> figures{diagram_figure(d, o.log_alpha, "diagram")};
  if (labelled) figures.push_back(shapes_figure(d));
  const bool drawn = output::render(o.out, figures);
  outputs.commit();
  progress.finish();
  std::cout << summary(d, seconds, o.out, labelled, drawn);
  return 0;
}

void register_diagram(CLI::App& app, Action& action) {
  auto options = std::make_shared<DiagramOptions>();
  auto* cmd = app.add_subcommand("diagram",
                                 "Bifurcation diagram: vertical state, branch points, branches of the given modes "
                                 "traced by pseudo-arclength continuation, labelled points; CSV tables and figures");
  cmd->add_option("--modes", options->modes, "modes to trace, N or N-M (default 1-5)")->check(mode_range(1, linear::modes_below(kMaxAlpha)));
  auto* alpha_max = cmd->add_option("--alpha-max", options->alpha_max,
                                    "end of every branch, dimensionless alpha = omega^2 l / g; above alpha_M of "
                                    "the last mode, at most 1e4 (default 200)")
                        ->transform(number_in(0.0, kMaxAlpha, "alpha_M of the last mode < alpha-max <= 1e4"));
  auto* omega_max = cmd->add_option("--omega-max", options->omega_max,
                                    "end of every branch as omega in rad/s (> 0), with --length, --gravity")
                        ->transform(kPositive);
  cmd->add_option("--accuracy", options->accuracy,
                  "relative accuracy a label's y_free must reach, else exit 3; it matters only within about 1e-5 "
                  "(relative) above alpha_n, where y_free inherits the rounding of alpha (default 1e-10)")
      ->transform(number_in(0.0, 1.0, "0 < accuracy <= 1"));
  auto* at = cmd->add_option("--at", options->at,
                             "labelled points (UZ): comma-separated alpha values, each in (alpha_N, alpha-max]")
                 ->delimiter(',')
                 ->transform(kPositive);
  auto* at_omega = cmd->add_option("--at-omega", options->at_omega,
                                   "labelled points (UZ) as comma-separated omega values in rad/s (> 0)")
                       ->delimiter(',')
                       ->transform(kPositive);
  alpha_max->excludes(omega_max);
  at->excludes(at_omega);
  options->input.add_scale_options(cmd);
  cmd->add_flag("--log-alpha", options->log_alpha, "logarithmic alpha axis in diagram.png/.svg");
  cmd->add_option("--out", options->out, "output folder, created if needed (default .)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_diagram(*options); }; });
}

}  // namespace helicoseir::cli
