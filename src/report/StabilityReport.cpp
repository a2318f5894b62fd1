#include "report/StabilityReport.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "output/Figure.hpp"
#include "shooting/ContinuumReference.hpp"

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

// Runs of constant stability along each branch (starting at its branch point y = 0), as CSV blocks
// separated by blank lines so that gnuplot draws each run as one line; neighbouring runs share a point.
std::pair<std::string, std::string> stability_runs(const std::vector<ancf::BranchStability>& branches) {
  std::ostringstream stable, unstable;
  stable << "mode,alpha,y_free\n";
  unstable << "mode,alpha,y_free\n";
  for (const auto& b : branches) {
    if (b.points.empty()) continue;
    struct Row {
      double alpha, y;
      bool stable;
    };
    std::vector<Row> rows;
    const bool first_stable = b.points.front().modal.unstable_count == 0;
    if (b.mode > 0) rows.push_back({b.alpha_start, 0.0, first_stable});
    for (const auto& p : b.points) rows.push_back({p.alpha, p.y_free, p.modal.unstable_count == 0});
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::ostringstream& target = rows[i].stable ? stable : unstable;
      if (i > 0 && rows[i].stable != rows[i - 1].stable) {
        // close the previous run at this point and open the new one at the previous point
        std::ostringstream& previous = rows[i - 1].stable ? stable : unstable;
        previous << b.mode << ',' << format_number(rows[i].alpha) << ',' << format_number(rows[i].y) << "\n\n";
        target << b.mode << ',' << format_number(rows[i - 1].alpha) << ',' << format_number(rows[i - 1].y) << '\n';
      }
      target << b.mode << ',' << format_number(rows[i].alpha) << ',' << format_number(rows[i].y) << '\n';
    }
    stable << '\n';
    unstable << '\n';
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
       "set key at graph 0.97, graph 0.92 right top box opaque\nplot ";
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
  s << "set multiplot layout " << rows << "," << columns
    << " title 'Lowest eigenvalues of K v = lambda M v along each branch (lambda < 0: divergence)'\n"
    << "set xlabel 'alpha'\nset ylabel 'lambda / (g/l)'\nset key bottom left font ',9'\n";
  const int shown = std::min(eigenvalues, 4);
  for (const auto& b : branches) {
    if (b.points.empty()) continue;
    s << "set title '" << (b.mode == 0 ? std::string("vertical state") : "mode " + std::to_string(b.mode)) << "'\n"
      << "plot 0 with lines lc 'gray' notitle";
    for (int k = 1; k <= shown; ++k) {
      s << ", 'stability.csv' using 2:($1==" << b.mode << " ? column(" << 7 + k << ") : NaN) with linespoints pt 7 ps 0.4 title 'lambda_" << k << "'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

// The equilibrium and, for each unstable eigenvector, the equilibrium displaced along it (largest nodal
// displacement 0.15 l), as x (down) against y.
output::DataFile unstable_shape_data(const ancf::EquilibriumStability& r, const ancf::AnalysisOptions& analysis,
                                     const std::string& name) {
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
  f.width = 1100;
  f.height = 700;
  std::ostringstream s;
  s << "set multiplot layout 1," << cases.size()
    << " title 'Paper cases: equilibrium (black) and its unstable eigenvectors (displaced, dashed)'\n"
    << "set xlabel 'y / l'\nset ylabel 'x / l (down)'\nset yrange [*:*] reverse\nset size ratio -1\n"
    << "set key bottom right font ',9'\n";
  for (const auto& [paper, result] : cases) {
    const std::string file = case_file(paper);
    f.data.push_back(unstable_shape_data(result, analysis, file));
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
  const PhysicalScales& s = settings.scales;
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
  j["si"] = si;
  return j;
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

std::vector<PaperCaseStability> analyze_paper_cases(const ancf::AnalysisOptions& analysis) {
  std::vector<PaperCaseStability> cases;
  for (const chain::PaperCase& c : chain::kPaperCases) cases.push_back({c, ancf::analyze_mode(c.alpha(), c.mode, analysis)});
  return cases;
}

std::string stability_report(const std::vector<ancf::BranchStability>& branches,
                             const std::vector<PaperCaseStability>& cases, const StabilityReportSettings& settings) {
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
    << "![diagram](diagram_stability.png) ![eigenvalues](eigenvalues.png)\n\n"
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
  s << "## The paper's cases\n\n![unstable modes](unstable_modes.png)\n\n";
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


void write_stability_outputs(const std::filesystem::path& dir, const std::vector<ancf::BranchStability>& branches,
                             const StabilityReportSettings& settings) {
  const std::vector<PaperCaseStability> cases = analyze_paper_cases(settings.analysis);
  const std::string csv = stability_csv(branches, settings);
  output::render(dir, {eigenvalue_figure(branches, csv, settings.analysis.stability.eigenvalues),
                       diagram_figure(branches), unstable_modes_figure(cases, settings.analysis)});
  write_file_atomically(dir / "report.md", stability_report(branches, cases, settings));
}

}  // namespace helicoseir::report
