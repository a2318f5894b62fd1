#include "report/Reproduction.hpp"

#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "compare/Comparison.hpp"
#include "continuation/BifurcationDiagram.hpp"
#include "linear/BesselLinearization.hpp"
#include "output/Figure.hpp"
#include "report/ComparisonReport.hpp"
#include "report/DiagramReport.hpp"
#include "report/GyroscopicReport.hpp"
#include "report/GyroscopicSweepReport.hpp"
#include "report/Json.hpp"
#include "chain/PaperCases.hpp"
#include "report/SimulationReport.hpp"
#include "report/StabilityReport.hpp"

namespace helicoseir::report {
namespace fs = std::filesystem;

namespace {

constexpr int kLastMode = 5;               // the diagram and the stability sweep show modes 1 to 5
constexpr double kDiagramAlphaMax = 60.0;  // past alpha_5 = 55.73, so that all five modes appear
constexpr double kSimulatedTime = 10.0;  // s: long enough for the damped runaway to settle on form 1

// A stage's folder under the reproduction's, created if needed.
fs::path stage_folder(const fs::path& out, const std::string& name) {
  const fs::path dir = out / name;
  ensure_writable_directory(dir);
  return dir;
}

std::string critical_section(const fs::path& out) {
  const PhysicalScales scales = chain::kPaperChain.scales();
  std::ostringstream csv, md;
  csv << "mode,j0,alpha,omega_rad_s\n";
  md << "## Critical values\n\nBranch points of the vertical state, `alpha_n = j0n^2/4`, and the hanging chain's "
        "angular frequencies `omega_n = (j0n/2) sqrt(g/l)` for l = 1 m, g = 9.81 m/s^2 ([critical.csv](critical.csv)).\n\n"
        "| n | j0n | alpha_n | omega_n (rad/s) |\n|---|---|---|---|\n";
  for (const auto& c : linear::critical_table(8, scales)) {
    csv << c.mode << ',' << format_number(c.j0) << ',' << format_number(c.alpha) << ',' << format_number(c.omega) << '\n';
    md << "| " << c.mode << " | " << format_number(c.j0, 12) << " | " << format_number(c.alpha, 12) << " | "
       << format_number(c.omega, 12) << " |\n";
  }
  write_file_atomically(out / "critical.csv", csv.str());
  return md.str() + "\n";
}

std::string case_name(const chain::PaperCase& c) {
  std::ostringstream name;
  name << "shape_alpha" << c.alpha() << "_mode" << c.mode;
  return name.str();
}

std::string paper_shapes_section(const fs::path& out, const shooting::ShootingOptions& options) {
  const shooting::ShootingSolver solver(options);
  output::Figure figure{"paper_shapes", "", {}, 700, 800};
  std::ostringstream plot, md;
  md << "## The paper's two cases\n\nRelative equilibria from the configuration equation (paper eq. 10), the initial "
        "shapes of the paper's Figs. 4 and 5 (figure `paper_shapes`, data beside it).\n\n"
        "| alpha | mode | omega (rad/s) | tau_free | y_free / l | x_free / l | t_top | phi_top (deg) | top tension / (mu g l) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  plot << "set title 'Relative equilibria of the paper''s cases (l = 1 m)'\n"
          "set xlabel 'y: distance from the rotation axis / l'\nset ylabel 'x: depth below the suspension point / l'\n"
          "set yrange [1.05:-0.05]\nset xrange [-0.6:0.6]\nset size ratio -1\nset key bottom right\n"
          "set arrow from 0,-0.05 to 0,1.05 nohead dt 3 lc rgb '#888888'\nplot ";
  bool first = true;
  for (const chain::PaperCase& c : chain::kPaperCases) {
    const shooting::Equilibrium e = solver.solve(c.alpha(), c.mode);
    std::ostringstream data;
    write_shape_csv(data, e);
    figure.data.push_back({case_name(c) + ".csv", data.str()});
    plot << (first ? "" : ", ") << "'" << case_name(c) << ".csv' using 3:2 with lines lw 2.5 title 'mode " << c.mode
         << ", alpha = " << c.alpha() << "'";
    first = false;
    md << "| " << c.alpha() << " | " << c.mode << " | " << format_number(c.omega, 6)
       << " | " << format_number(e.tau_free, 12) << " | " << format_number(e.y_free, 12) << " | "
       << format_number(e.x_free, 12) << " | " << format_number(e.t_top, 12) << " | "
       << format_number(e.phi_top_deg, 12) << " | " << format_number(e.top_tension, 12) << " |\n";
  }
  plot << "\n";
  figure.script = plot.str();
  const bool drawn = output::render(out, figure);
  return md.str() + "\n" + output::markdown_figure("paper shapes", "paper_shapes", drawn) + "\n\n";
}

std::string diagram_section(const fs::path& out, const shooting::ShootingOptions& options) {
  continuation::DiagramSettings settings;
  settings.first_mode = 1;
  settings.last_mode = kLastMode;
  settings.alpha_max = kDiagramAlphaMax;
  for (const chain::PaperCase& c : chain::kPaperCases) settings.labels.push_back(c.alpha());
  settings.shooting = options;
  continuation::validate(settings);
  const bool drawn = output::was_drawn(write_diagram(stage_folder(out, "diagram"), continuation::compute_diagram(settings),
                                                     {.shapes = true, .log_alpha = false}),
                                       "diagram");
  return "## Bifurcation diagram\n\nModes 1-5 by pseudo-arclength continuation to alpha = 60 (mode 5 is born at "
         "alpha_5 = 55.73, beyond the paper's range of 50), branch points on the vertical state, the paper's two cases "
         "labelled ([branches.csv](diagram/branches.csv), "
         "[special_points.csv](diagram/special_points.csv)).\n\n" +
         output::markdown_figure("diagram", "diagram/diagram", drawn) + "\n\n" +
         output::markdown_figure("shapes at the labelled points", "diagram/shapes", drawn) + "\n\n";
}

std::string stability_section(const fs::path& out, const shooting::ShootingOptions& seed) {
  ancf::SweepOptions sweep;
  for (int m = 0; m <= kLastMode; ++m) sweep.modes.push_back(m);  // the vertical state and the branches
  sweep.alpha_max = kDiagramAlphaMax;
  sweep.analysis.elements = default_elements(kDiagramAlphaMax);
  sweep.analysis.shooting = seed;
  sweep.analysis.validate();
  sweep.validate();
  const fs::path dir = stage_folder(out, "stability");
  const auto branches = ancf::sweep_stability(sweep);
  const bool drawn = output::was_drawn(
      write_stability_outputs(dir, branches, sweep, {.scales = chain::kPaperChain.scales(), .analysis = sweep.analysis}),
      "diagram_stability");
  const std::string failed = failure_summary(branches, dir.string());
  if (!failed.empty()) throw ConvergenceError(failed);
  return "## Modal stability (ANCF, 64 elements)\n\nEvery branch to alpha = 60 (as the diagram) and the paper's cases: number of "
         "unstable directions, eigenvalues, unstable eigenvectors ([report](stability/report.md), "
         "[stability.csv](stability/stability.csv)). Stable parts solid, unstable dashed.\n\n" +
         output::markdown_figure("stability diagram", "stability/diagram_stability", drawn) + "\n\n" +
         output::markdown_figure("eigenvalues", "stability/eigenvalues", drawn) + "\n\n" +
         output::markdown_figure("unstable eigenvectors", "stability/unstable_modes", drawn) + "\n\n";
}

// The paper's cases in space, and the window map of the vertical state and modes 1-5 to alpha = 60.
std::string spatial_section(const fs::path& out, const shooting::ShootingOptions& seed) {
  gyroscopic::GyroscopicSweepOptions sweep;
  sweep.modes.clear();  // its default is modes 1-5 without the vertical state
  for (int m = 0; m <= kLastMode; ++m) sweep.modes.push_back(m);
  sweep.alpha_max = kDiagramAlphaMax;
  sweep.analysis.elements = default_elements_in_space(kDiagramAlphaMax);
  sweep.analysis.shooting = seed;
  sweep.validate();
  const fs::path dir = stage_folder(out, "stability3d");
  const std::vector<GyroscopicCase> cases = analyze_paper_cases_in_space(sweep.analysis);
  write_file_atomically(dir / "paper_cases.csv", gyroscopic_cases_csv(cases));
  const gyroscopic::GyroscopicSweep map = gyroscopic::gyroscopic_sweep(sweep);
  const std::vector<std::string> written = write_spatial_outputs(dir, map, sweep);
  const std::string failed = spatial_failure_summary(map, dir.string());
  if (!failed.empty()) throw ConvergenceError(failed);
  const bool drawn = output::was_drawn(written, "diagram_3d");
  const std::string figures = output::markdown_figure("diagram in space", "stability3d/diagram_3d", drawn) + "\n\n" +
                              output::markdown_figure("Krein diagram", "stability3d/krein", drawn) + "\n\n" +
                              output::markdown_figure("growth rate", "stability3d/growth_rate", drawn) + "\n\n";
  return "## Stability in space (the Coriolis force)\n\nThe paper's two cases on the ANCF cable in space (" +
         std::to_string(sweep.analysis.elements) +
         " elements), the spectrum of (lambda^2 M + lambda (G + gamma M) + K) x = 0 about the planar equilibrium, "
         "undamped and with the paper's damping relative to the rotating frame "
         "([paper_cases.csv](stability3d/paper_cases.csv)). In the plane only the in-plane negative stiffness "
         "counts (every such direction a divergence); in space the Coriolis force can hold an even number of them "
         "(gyroscopic stabilization, verdict `stable`) or turn them into flutter, and any damping undoes it "
         "(Kelvin-Tait-Chetaev: as many unstable eigenvalues as negative stiffness directions).\n\n" +
         gyroscopic_cases_markdown(cases) +
         "\n### Flutter windows of modes 1-5 to alpha = 60 (undamped)\n\n([report](stability3d/report.md), "
         "[stability3d.csv](stability3d/stability3d.csv), [flutter_windows.csv](stability3d/flutter_windows.csv))\n\n" +
         flutter_windows_markdown(map) + "\n" + figures;
}

std::string simulation_section(const fs::path& out, const shooting::ShootingOptions& options) {
  std::ostringstream md;
  md << "## Dynamics: the paper's Figs. 4 and 5\n\nDamped (gamma = 10 1/s) rotating-frame dynamics of the ANCF "
        "chain (E = 1e10 Pa) started at rest from the higher forms.\n\n";
  for (const chain::PaperCase& c : chain::kPaperCases) {
    const std::string folder = "simulation_mode" + std::to_string(c.mode);
    dynamics::ChainSimulationOptions run = paper_simulation(c, kSimulatedTime);
    run.shooting = options;
    // The paper's runs are within every thinning limit: no notes to pass on.
    const bool drawn =
        output::was_drawn(write_simulation_outputs(stage_folder(out, folder), run, dynamics::simulate_chain(run), {}).written,
                          "frames");
    md << "### Form " << c.mode << ", omega = " << c.omega << " rad/s\n\n[summary.json](" << folder
       << "/summary.json)\n\n" << output::markdown_figure("frames", folder + "/frames", drawn) << "\n\n"
       << output::markdown_figure("history", folder + "/history", drawn) << "\n\n";
  }
  return md.str();
}

std::string comparison_section(const fs::path& out, const ReproductionSettings& settings) {
  const std::string& name = settings.comparison_name;
  const bool drawn = output::was_drawn(
      write_comparison(stage_folder(out, "comparison"), compare::compare(settings.comparison_data, name), false),
      "comparison");
  return "## Comparison with data\n\nThe model against the points of `" + fs::path(name).filename().string() +
         "` ([residuals.csv](comparison/residuals.csv)).\n\n" +
         output::markdown_figure("comparison", "comparison/comparison", drawn) + "\n\n";
}

}  // namespace

std::string reproduction_preamble() {
  return "# helicoseir: the rotating chain of Yoo, Dmitrochenko and Pogorelov, reproduced\n\n"
         "All values dimensionless (lengths / l, alpha = omega^2 l / g) unless units are given.\n\n";
}

std::vector<ReproductionStage> reproduction_stages(const ReproductionSettings& settings) {
  return {
      {"critical values", critical_section},
      {"paper cases", [settings](const fs::path& out) { return paper_shapes_section(out, settings.shooting); }},
      {"bifurcation diagram", [settings](const fs::path& out) { return diagram_section(out, settings.shooting); }},
      {"stability of every branch",
       [settings](const fs::path& out) { return stability_section(out, settings.stability_seed); }},
      {"stability in space", [settings](const fs::path& out) { return spatial_section(out, settings.stability_seed); }},
      {"simulations of the paper's Figs. 4 and 5",
       [settings](const fs::path& out) { return simulation_section(out, settings.shooting); }},
      {"simulations in space", [settings](const fs::path& out) { return space_simulation_section(out, settings.shooting); }},
      {"comparison with data", [settings](const fs::path& out) { return comparison_section(out, settings); }},
  };
}

}  // namespace helicoseir::report
