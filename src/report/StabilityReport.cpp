#include "report/StabilityReport.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "common/Errors.hpp"
#include "output/Figure.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {

namespace {

// Eigenvalues in SI (1/s^2): lambda g / l.
double si_eigenvalue(double lambda, const PhysicalScales& scales) { return lambda * scales.gravity / scales.length; }

// Oscillation frequency in Hz (lambda > 0) or divergence rate in 1/s (lambda < 0).
double frequency_hz(double lambda, const PhysicalScales& s) {
  return std::sqrt(std::max(0.0, si_eigenvalue(lambda, s))) / (2.0 * std::numbers::pi);
}
double growth_rate(double lambda, const PhysicalScales& s) { return std::sqrt(std::max(0.0, -si_eigenvalue(lambda, s))); }

std::string flags(const ancf::EquilibriumStability& p) {
  std::string f;
  auto add = [&](const char* flag) {
    if (!f.empty()) f.push_back(';');
    f.append(flag);
  };
  if (p.locking_suspected) add("locking");
  if (p.count_mismatch) add("count_mismatch");
  return f;
}

struct DrawnPoint {
  double alpha, y;
};
struct StabilityRun {
  bool stable;
  std::vector<DrawnPoint> points;
};

// Where a branch's drawing changes style, so that it changes where its stability does: for the vertical
// state at the branch points alpha_n (its count steps up there), elsewhere halfway between the samples.
std::vector<double> vertical_state_breaks(double alpha_max) {
  const shooting::ContinuumReference continuum;
  std::vector<double> breaks;
  for (int n = 1; continuum.mode_exists(n, alpha_max); ++n) breaks.push_back(continuum.critical_alpha(n));
  return breaks;
}

// The vertical state from alpha = 0, cut at each alpha_n; a piece is stable when its samples are (a piece
// without samples, narrower than the sampling, takes the continuum's verdict: stable only below alpha_1).
std::vector<StabilityRun> vertical_state_runs(const ancf::BranchStability& b) {
  const double alpha_max = b.points.back().alpha;
  std::vector<double> edges = {0.0};
  for (double a : vertical_state_breaks(alpha_max)) edges.push_back(a);
  edges.push_back(alpha_max);
  std::vector<StabilityRun> runs;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    bool any = false, stable = true;
    for (const auto& p : b.points) {
      if (p.alpha > edges[k] && p.alpha <= edges[k + 1]) {
        any = true;
        stable = stable && p.modal.unstable_count == 0;
      }
    }
    if (!any) stable = k == 0;
    if (!runs.empty() && runs.back().stable == stable) {
      runs.back().points.push_back({edges[k + 1], 0.0});
    } else {
      runs.push_back({stable, {{edges[k], 0.0}, {edges[k + 1], 0.0}}});
    }
  }
  return runs;
}

// The drawn line steps by at most this in y (per l): the sweep's samples are even in alpha, and near onset
// the branch rises like a square root, which straight lines between them would turn into a wedge.
constexpr double kDrawnStep = 0.01;

// Points of the continuum branch (shooting) strictly between two drawn points, even in sqrt(alpha - from)
// after the branch point and even in alpha elsewhere; their y has the sign of `to`'s.
void add_continuum_points(const shooting::ShootingSolver& solver, int mode, DrawnPoint from, DrawnPoint to,
                          bool from_branch_point, std::vector<DrawnPoint>& out) {
  const int steps = static_cast<int>(std::ceil(std::abs(to.y - from.y) / kDrawnStep));
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const double alpha = from.alpha + (to.alpha - from.alpha) * (from_branch_point ? t * t : t);
    try {
      out.push_back({alpha, std::copysign(std::abs(solver.solve(alpha, mode).y_free), to.y)});
    } catch (const ConvergenceError&) {
      // a point not drawn: the line goes straight there
    }
  }
}

// A branch from its branch point (y = 0) through its samples, a new run wherever the verdict changes; between
// the samples the line follows the continuum branch.
std::vector<StabilityRun> branch_runs(const ancf::BranchStability& b) {
  const shooting::ShootingSolver solver;
  std::vector<StabilityRun> runs = {{b.points.front().modal.unstable_count == 0, {{b.alpha_start, 0.0}}}};
  for (const auto& p : b.points) {
    const bool stable = p.modal.unstable_count == 0;
    const DrawnPoint last = runs.back().points.back(), next = {p.alpha, p.y_free};
    if (stable != runs.back().stable) {
      const DrawnPoint middle = {0.5 * (last.alpha + next.alpha), 0.5 * (last.y + next.y)};
      runs.back().points.push_back(middle);
      runs.push_back({stable, {middle}});
    } else {
      add_continuum_points(solver, b.mode, last, next, last.alpha == b.alpha_start, runs.back().points);
    }
    runs.back().points.push_back(next);
  }
  return runs;
}

// The runs as CSV blocks separated by blank lines, so that gnuplot draws each run as one line.
std::pair<std::string, std::string> stability_runs(const std::vector<ancf::BranchStability>& branches) {
  std::ostringstream stable, unstable;
  stable << "mode,alpha,y_free\n";
  unstable << "mode,alpha,y_free\n";
  for (const auto& b : branches) {
    if (b.points.empty()) continue;
    for (const StabilityRun& run : b.mode == 0 ? vertical_state_runs(b) : branch_runs(b)) {
      std::ostringstream& target = run.stable ? stable : unstable;
      for (const DrawnPoint& p : run.points) {
        target << b.mode << ',' << format_number(p.alpha) << ',' << format_number(p.y) << '\n';
      }
      target << '\n';
    }
  }
  return {stable.str(), unstable.str()};
}

output::Figure diagram_figure(const std::vector<ancf::BranchStability>& branches) {
  const auto [stable, unstable] = stability_runs(branches);
  output::Figure f;
  f.name = "diagram_stability";
  f.data = {{"diagram_stable.csv", stable}, {"diagram_unstable.csv", unstable}};
  std::ostringstream s;
  s << "set title 'Planar equilibria and their ANCF stability (mirror branches -y drawn alike)'\n"
       "set xlabel 'alpha = omega^2 l / g'\nset ylabel 'free-end radius y_{free} / l'\n"
       "set key outside bottom center horizontal maxcols 4 samplen 2.5\n"
       "set autoscale yfix\nset offsets 0, 0, graph 0.06, graph 0.06\nplot ";
  for (const auto& b : branches) {
    if (b.points.empty()) continue;
    const std::string colour = b.mode == 0 ? "'black'" : std::to_string(b.mode);
    const std::string title = b.mode == 0 ? "vertical state" : "mode " + std::to_string(b.mode);
    const std::string pick = "($1==" + std::to_string(b.mode) + " ? ";
    s << "'diagram_stable.csv' using 2:" << pick << "$3 : NaN) with lines lw 2.5 lc " << colour << " title '"
      << title << "', '' using 2:" << pick << "-$3 : NaN) with lines lw 2.5 lc " << colour << " notitle, "
      << "'diagram_unstable.csv' using 2:" << pick << "$3 : NaN) with lines lw 1.5 dt 2 lc " << colour
      << " notitle, '' using 2:" << pick << "-$3 : NaN) with lines lw 1.5 dt 2 lc " << colour << " notitle, \\\n  ";
  }
  s << "keyentry with lines lw 2.5 lc 'gray40' title 'stable (solid)', "
       "keyentry with lines lw 1.5 dt 2 lc 'gray40' title 'unstable (dashed)'\n";
  f.script = s.str();
  return f;
}

output::Figure eigenvalue_figure(const std::vector<ancf::BranchStability>& branches, const std::string& csv,
                                 int eigenvalues) {
  output::Figure f;
  f.name = "eigenvalues";
  f.data = {{"stability.csv", csv}};
  int panels = 0;
  for (const auto& b : branches) panels += b.points.empty() ? 0 : 1;
  const int columns = panels > 3 ? 3 : std::max(panels, 1);
  const int rows = (panels + columns - 1) / columns;
  f.width = 420 * columns;
  f.height = 340 * rows;
  std::ostringstream s;
  // Fixed margins make every panel the same size whatever its tick labels; one key for all panels (the
  // colours mean the same in each), below them, where it covers no data.
  const double key_band = 0.3 / (rows + 1);  // of the figure's height, for the key and the last x label
  s << "set multiplot layout " << rows << "," << columns << " margins 0.08, 0.98, " << key_band + 0.06 << ", "
    << 1.0 - 0.3 / (rows + 1) << " spacing 0.09, " << 0.5 / (rows + 1)
    << " title 'Lowest eigenvalues of K v = lambda M v along each branch (lambda < 0: divergence)'\n"
    << "set xlabel 'alpha'\nset ylabel 'lambda / (g/l)'\n"
    << "set key at screen 0.5, screen 0.02 center bottom horizontal maxcols 4 samplen 2\n";
  const int shown = std::min(eigenvalues, 4);
  bool first = true;
  for (const auto& b : branches) {
    if (b.points.empty()) continue;
    s << (first ? "" : "unset key\n") << "set title '"
      << (b.mode == 0 ? std::string("vertical state") : "mode " + std::to_string(b.mode)) << "'\n"
      << "plot 0 with lines lc 'gray' notitle";
    for (int k = 1; k <= shown; ++k) {
      s << ", 'stability.csv' using 2:($1==" << b.mode << " ? column(" << 7 + k << ") : NaN) with linespoints lt "
        << k << " pt 7 ps 0.4 title 'lambda_" << k << "'";
    }
    s << "\n";
    first = false;
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

// The equilibrium and, for each unstable eigenvector, the equilibrium displaced along it (largest nodal
// displacement 0.15 l), as x (down) against y.
// The box that holds every drawn curve, so that the panels share their scale and size.
struct Extent {
  double y_min = 0.0, y_max = 0.0, x_max = 0.0;
  void include(double x, double y) {
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
    x_max = std::max(x_max, x);
  }
};

output::DataFile unstable_shape_data(const ancf::EquilibriumStability& r, const ancf::AnalysisOptions& analysis,
                                     const std::string& name, Extent& extent) {
  const auto model = ancf::make_model(r.alpha, analysis);  // the plane, as the sweep's analysis
  const int unstable = r.modal.unstable_count;
  std::vector<decltype(model.centerline(r.q, 4))> curves = {model.centerline(r.q, 4)};
  for (int k = 0; k < unstable; ++k) {
    const Eigen::VectorXd v = r.modal.eigenvectors.col(k);
    double largest = 0.0;  // positions are coordinates: the nodes of v are the nodal displacements
    for (const auto& node : model.node_positions(v)) largest = std::max(largest, node.norm());
    curves.push_back(model.centerline(r.q + (0.15 / largest) * v, 4));
  }
  std::ostringstream out;
  out << "x_equilibrium,y_equilibrium";
  for (int k = 1; k <= unstable; ++k) out << ",x_unstable_" << k << ",y_unstable_" << k;
  out << '\n';
  for (std::size_t i = 0; i < curves[0].size(); ++i) {
    for (std::size_t c = 0; c < curves.size(); ++c) {
      out << (c ? "," : "") << format_number(curves[c][i][0]) << ',' << format_number(curves[c][i][1]);
      extent.include(curves[c][i][0], curves[c][i][1]);
    }
    out << '\n';
  }
  return {name, out.str()};
}

std::string case_file(const chain::PaperCase& c) {
  std::ostringstream s;
  s << "unstable_modes_alpha" << c.alpha() << "_mode" << c.mode << ".csv";
  return s.str();
}

output::Figure unstable_modes_figure(const std::vector<PaperCaseStability>& cases,
                                     const ancf::AnalysisOptions& analysis) {
  output::Figure f;
  f.name = "unstable_modes";
  // A panel's width per case, so that one case is not drawn in the left half of an empty figure.
  const int panels = static_cast<int>(cases.size());
  f.width = 150 + 475 * panels;
  f.height = 700;
  std::ostringstream s;
  s << "set multiplot layout 1," << panels << " margins " << format_number(0.14 / panels, 3)
    << ", 0.98, 0.24, 0.86 spacing 0.1, 0"
    << " title \"Paper cases: equilibrium (black) and its unstable eigenvectors\\n(dashed: displaced along each by "
       "0.15 l at the largest node)\"\n"
    << "set xlabel 'y / l'\nset ylabel 'x / l (down)'\nset size ratio -1\n"
    << "set xtics 0.1\nset key outside bottom center vertical font ',10'\n";
  Extent extent;
  std::vector<output::DataFile> files;
  for (const auto& [paper, result] : cases) files.push_back(unstable_shape_data(result, analysis, case_file(paper), extent));
  const double pad = 0.03;
  s << "set xrange [" << format_number(extent.y_min - pad, 3) << ':' << format_number(extent.y_max + pad, 3) << "]\n"
    << "set yrange [" << format_number(extent.x_max + pad, 3) << ':' << -pad << "]\n";
  f.data = files;
  for (const auto& [paper, result] : cases) {
    const std::string file = case_file(paper);
    s << "set title 'alpha = " << paper.alpha() << ", mode " << paper.mode << "'\n"
      << "plot '" << file << "' using 2:1 with lines lw 2.5 lc 'black' title 'equilibrium'";
    for (int k = 1; k <= result.modal.unstable_count; ++k) {
      s << ", '' using " << 2 * k + 2 << ":" << 2 * k + 1 << " with lines lw 1.8 dt 2 title 'unstable " << k
        << ", lambda = " << format_number(result.modal.eigenvalues[k - 1], 4) << " g/l'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

// Why a sweep has no paper case: what would include each.
std::string paper_cases_outside() {
  std::ostringstream s;
  s << "None inside this sweep: ";
  for (const chain::PaperCase& c : chain::kPaperCases) {
    s << (&c == chain::kPaperCases ? "" : "; ") << "mode " << c.mode << " at alpha = " << c.alpha()
      << " needs --modes with " << c.mode << " and --alpha-max >= " << c.alpha();
  }
  s << ".\n\n";
  return s.str();
}

std::string eigen_table(const ancf::EquilibriumStability& p, const StabilityReportSettings& settings) {
  const PhysicalScales& scales = settings.scales;
  std::ostringstream s;
  s << "| k | lambda (g/l) | lambda (1/s^2) | frequency (Hz) | divergence rate (1/s) |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0;
       k < p.modal.eigenvalues.size() && static_cast<int>(k) < settings.analysis.stability.eigenvalues; ++k) {
    const double v = p.modal.eigenvalues[k];
    s << "| " << k + 1 << " | " << format_number(v, 6) << " | " << format_number(si_eigenvalue(v, scales), 6)
      << " | " << (v > 0 ? format_number(frequency_hz(v, scales), 6) : "-") << " | "
      << (v < 0 ? format_number(growth_rate(v, scales), 6) : "-") << " |\n";
  }
  return s.str();
}

}  // namespace

int default_elements(double alpha) { return alpha > 100.0 ? 256 : 64; }

int default_elements_in_space(double alpha) { return alpha > 100.0 ? 256 : 128; }

nlohmann::ordered_json point_json(const ancf::EquilibriumStability& r, const StabilityReportSettings& settings) {
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(r.alpha);
  j["mode"] = r.mode;
  j["elements"] = r.elements;
  j["axial_stiffness"] = round_significant(settings.analysis.axial_stiffness);
  j["unstable_count"] = r.modal.unstable_count;
  j["inertia_unstable_count"] = r.modal.inertia_unstable;
  nlohmann::ordered_json values = nlohmann::ordered_json::array();
  for (double v : r.modal.eigenvalues) values.push_back(round_significant(v));
  j["eigenvalues"] = values;
  j["y_free"] = round_significant(r.y_free);
  j["y_free_shooting"] = round_significant(r.y_free_shooting);
  j["x_free"] = round_significant(r.x_free);
  j["min_tension"] = round_significant(r.min_tension);
  j["max_tension_error"] = round_significant(r.max_tension_error);
  j["newton_iterations"] = r.newton_iterations;
  j["warnings"] = r.warnings;
  if (settings.si) j["si"] = si_json(r, settings.scales);
  return j;
}

nlohmann::ordered_json si_json(const ancf::EquilibriumStability& r, const PhysicalScales& s) {
  nlohmann::ordered_json si;
  si["omega_rad_s"] = round_significant(s.omega_from_alpha(r.alpha));
  nlohmann::ordered_json lambda_si = nlohmann::ordered_json::array(), hz = nlohmann::ordered_json::array(),
                         rates = nlohmann::ordered_json::array();
  for (double v : r.modal.eigenvalues) {
    lambda_si.push_back(round_significant(si_eigenvalue(v, s)));
    if (v > 0.0) hz.push_back(round_significant(frequency_hz(v, s)));
    if (v < 0.0) rates.push_back(round_significant(growth_rate(v, s)));
  }
  si["eigenvalues_per_s2"] = lambda_si;
  si["frequencies_hz"] = hz;
  si["divergence_rates_per_s"] = rates;
  return si;
}

std::string stability_csv(const std::vector<ancf::BranchStability>& branches, const StabilityReportSettings& settings) {
  const int eigenvalues = settings.analysis.stability.eigenvalues;
  std::ostringstream out;
  out << "mode,alpha,omega_rad_s,y_free,y_free_shooting,unstable_count,inertia_unstable_count";
  for (int k = 1; k <= eigenvalues; ++k) out << ",lambda_" << k;
  out << ",min_tension,max_tension_error,flags\n";
  for (const auto& b : branches) {
    for (const auto& p : b.points) {
      out << p.mode << ',' << format_number(p.alpha) << ',' << format_number(settings.scales.omega_from_alpha(p.alpha))
          << ',' << format_number(p.y_free) << ',' << format_number(p.y_free_shooting) << ','
          << p.modal.unstable_count << ',' << p.modal.inertia_unstable;
      for (int k = 0; k < eigenvalues; ++k) {
        out << ',';
        if (k < static_cast<int>(p.modal.eigenvalues.size())) out << format_number(p.modal.eigenvalues[k]);
      }
      out << ',' << format_number(p.min_tension) << ',' << format_number(p.max_tension_error) << ',' << flags(p)
          << '\n';
    }
  }
  return out.str();
}

std::string planar_eigenvector_csv(const ancf::EquilibriumStability& r, const ancf::AnalysisOptions& analysis) {
  const auto model = ancf::make_model(r.alpha, analysis);
  const auto equilibrium = model.node_positions(r.q);
  std::ostringstream out;
  out << "k,lambda,s,x,y,dx,dy,dx_unit,dy_unit\n";
  for (Eigen::Index k = 0; k < r.modal.eigenvectors.cols(); ++k) {
    Eigen::VectorXd v = r.modal.eigenvectors.col(k);
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v(largest) < 0.0) v = -v;  // the solver's sign is arbitrary: one fixed for every run
    // Positions are coordinates: the nodes of a vector of coordinates are its nodal displacements.
    const auto nodes = model.node_positions(v);
    double unit = 0.0;
    for (const auto& node : nodes) unit = std::max(unit, node.norm());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      out << k + 1 << ',' << format_number(r.modal.eigenvalues[k]) << ','
          << format_number(static_cast<double>(i) / r.elements) << ',' << format_number(equilibrium[i][0]) << ','
          << format_number(equilibrium[i][1]) << ',' << format_number(nodes[i][0]) << ',' << format_number(nodes[i][1])
          << ',' << format_number(nodes[i][0] / unit) << ',' << format_number(nodes[i][1] / unit) << '\n';
    }
  }
  return out.str();
}

std::vector<PaperCaseStability> analyze_paper_cases(const ancf::SweepOptions& sweep) {
  std::vector<PaperCaseStability> cases;
  for (const chain::PaperCase& c : chain::kPaperCases) {
    const bool traced = std::find(sweep.modes.begin(), sweep.modes.end(), c.mode) != sweep.modes.end();
    if (traced && c.alpha() <= sweep.alpha_max) cases.push_back({c, ancf::analyze_mode(c.alpha(), c.mode, sweep.analysis)});
  }
  return cases;
}

std::string stability_report(const std::vector<ancf::BranchStability>& branches,
                             const std::vector<PaperCaseStability>& cases, const StabilityReportSettings& settings,
                             bool drawn) {
  const ancf::AnalysisOptions& analysis = settings.analysis;
  std::ostringstream s;
  s << "# Modal stability of the planar helicoseir (ANCF)\n\n"
    << analysis.elements << " elements, EA/(mu g l) = " << format_number(analysis.axial_stiffness, 6)
    << ", EI/(mu g l^3) = " << format_number(analysis.bending_stiffness, 6)
    << (analysis.discretization.strain_degree == ancf::Discretization::kPointwiseStrain
            ? ", pointwise Green strain (locking-prone)"
            : ", axial strain projected on linears per element")
    << "; SI values for l = " << format_number(settings.scales.length, 6)
    << " m, g = " << format_number(settings.scales.gravity, 6) << " m/s^2. "
    << "Eigenvalues of K v = lambda M v in the rotating plane: lambda > 0 an oscillation at sqrt(lambda), "
       "lambda < 0 a divergence; the number of negative eigenvalues is the number of unstable directions "
       "(cross-checked with the LDL^T inertia of K).\n\n"
    << output::markdown_figure("diagram", "diagram_stability", drawn) << ' '
    << output::markdown_figure("eigenvalues", "eigenvalues", drawn) << "\n\n"
    << "Data: [stability.csv](stability.csv).\n\n## Unstable directions along each branch\n\n";
  int flagged = 0;
  for (const auto& b : branches) {
    s << "### " << (b.mode == 0 ? std::string("Vertical state") : "Mode " + std::to_string(b.mode)) << "\n\n";
    if (b.points.empty()) {
      if (b.failures.empty()) {
        s << "Exists only above alpha_" << b.mode << " = " << format_number(b.alpha_start, 6)
          << ", beyond the sweep.\n\n";
      } else {
        s << "No point converged (see Checks).\n\n";
      }
      continue;
    }
    if (b.mode == 0) {
      s << "The count steps up by one at each branch point alpha_n = j0n^2/4 (";
      const shooting::ContinuumReference continuum;
      for (int n = 1; continuum.mode_exists(n, b.points.back().alpha); ++n) {
        s << (n > 1 ? ", " : "") << format_number(continuum.critical_alpha(n), 6);
      }
      s << "); the table gives the sampled points.\n\n";
    }
    s << "| first sampled alpha | last sampled alpha | unstable directions |\n|---|---|---|\n";
    std::size_t start = 0;
    for (std::size_t i = 1; i <= b.points.size(); ++i) {
      if (i == b.points.size() || b.points[i].modal.unstable_count != b.points[start].modal.unstable_count) {
        s << "| " << format_number(b.points[start].alpha, 6) << " | " << format_number(b.points[i - 1].alpha, 6)
          << " | " << b.points[start].modal.unstable_count << " |\n";
        start = i;
      }
    }
    for (const auto& p : b.points) flagged += p.warnings.empty() ? 0 : 1;
    s << "\nAt alpha = " << format_number(b.points.back().alpha, 6) << " (omega = "
      << format_number(settings.scales.omega_from_alpha(b.points.back().alpha), 6) << " rad/s):\n\n"
      << eigen_table(b.points.back(), settings) << '\n';
  }
  s << "## The paper's cases\n\n"
    << (cases.empty() ? paper_cases_outside() : output::markdown_figure("unstable modes", "unstable_modes", drawn) + "\n\n");
  for (const auto& [paper, result] : cases) {
    s << "### alpha = " << paper.alpha() << ", mode " << paper.mode << " (omega = "
      << format_number(settings.scales.omega_from_alpha(paper.alpha()), 6) << " rad/s): "
      << result.modal.unstable_count << " unstable direction(s)\n\n"
      << eigen_table(result, settings) << "\nShapes: [" << case_file(paper) << "](" << case_file(paper) << ").\n\n";
  }
  s << "## Checks\n\n" << flagged << " sweep point(s) carry warnings (locking or a count mismatch); see the "
    << "flags column of stability.csv.\n";
  std::ostringstream failed;
  for (const auto& b : branches) {
    for (const auto& f : b.failures) {
      failed << "| " << b.mode << " | " << format_number(f.alpha, 6) << " | " << f.reason << " |\n";
    }
  }
  if (!failed.str().empty()) {
    s << "\nThese sweep points did not converge and are not in stability.csv:\n\n| mode | alpha | reason |\n"
         "|---|---|---|\n"
      << failed.str();
  }
  return s.str();
}

std::string failure_summary(const std::vector<ancf::BranchStability>& branches, const std::string& dir) {
  std::size_t total = 0, failed = 0;
  std::ostringstream where;
  for (const auto& b : branches) {
    total += b.points.size() + b.failures.size();
    if (b.failures.empty()) continue;
    failed += b.failures.size();
    where << (where.str().empty() ? "" : "; ") << "mode " << b.mode << " at alpha";
    for (const auto& f : b.failures) where << ' ' << format_number(f.alpha, 6);
  }
  if (failed == 0) return "";
  return "stability: " + std::to_string(failed) + " of " + std::to_string(total) +
         " sweep points did not converge (" + where.str() + "); the others are in " + dir +
         "/stability.csv, the reasons in " + dir + "/report.md; more --elements or other --points may help";
}


std::vector<std::string> write_stability_outputs(const std::filesystem::path& dir,
                                                 const std::vector<ancf::BranchStability>& branches,
                                                 const ancf::SweepOptions& sweep,
                                                 const StabilityReportSettings& settings) {
  const std::vector<PaperCaseStability> cases = analyze_paper_cases(sweep);
  const std::string csv = stability_csv(branches, settings);
  std::vector<output::Figure> figures = {eigenvalue_figure(branches, csv, settings.analysis.stability.eigenvalues),
                                         diagram_figure(branches)};
  if (!cases.empty()) figures.push_back(unstable_modes_figure(cases, settings.analysis));
  const bool drawn = output::render(dir, figures);
  write_file_atomically(dir / "report.md", stability_report(branches, cases, settings, drawn));
  std::vector<std::string> written = output::written_files(figures, drawn);
  written.push_back("report.md");
  return written;
}

std::string stability_summary(const std::vector<ancf::BranchStability>& branches, const std::string& out,
                              const std::vector<std::string>& written) {
  std::size_t points = 0;
  for (const auto& b : branches) points += b.points.size();
  return "stability: " + std::to_string(branches.size()) + " branches, " + std::to_string(points) + " points; " +
         output::wrote_line(out, written) + "\n";
}

}  // namespace helicoseir::report
