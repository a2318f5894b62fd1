#include "cli/ReproduceCommand.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/CompareCommand.hpp"
#include "cli/DiagramCommand.hpp"
#include "cli/Serialize.hpp"
#include "cli/SimulateCommand.hpp"
#include "cli/StabilityCommand.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "linear/BesselLinearization.hpp"
#include "output/Figure.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::cli {
namespace fs = std::filesystem;

namespace {

// The paper's two simulated cases (section 4): l = 1 m, g = 9.81 m/s^2.
struct PaperCase {
  double alpha;
  int mode;
  double omega;  // rad/s
};
constexpr PaperCase kPaperCases[] = {{14.7, 2, 12.0}, {40.8, 3, 20.0}};
constexpr double kDiagramAlphaMax = 60.0;  // past alpha_5 = 55.73, so that all five modes appear
constexpr double kSimulatedTime = 10.0;  // s: long enough for the damped runaway to settle on form 1

std::string critical_section(const fs::path& out) {
  const PhysicalScales scales;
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

std::string case_name(const PaperCase& c) {
  std::ostringstream name;
  name << "shape_alpha" << c.alpha << "_mode" << c.mode;
  return name.str();
}

std::string paper_shapes_section(const fs::path& out) {
  const shooting::ShootingSolver solver;
  output::Figure figure{"paper_shapes", "", {}, 700, 800};
  std::ostringstream plot, md;
  md << "## The paper's two cases\n\nRelative equilibria from the configuration equation (paper eq. 10), the initial "
        "shapes of the paper's Figs. 4 and 5 ([paper_shapes.png](paper_shapes.png), data beside it).\n\n"
        "| alpha | mode | omega (rad/s) | tau_free | y_free / l | x_free / l | t_top | phi_top (deg) | top tension / (mu g l) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  plot << "set title 'Relative equilibria of the paper''s cases (l = 1 m)'\n"
          "set xlabel 'y: distance from the rotation axis / l'\nset ylabel 'x: depth below the suspension point / l'\n"
          "set yrange [1.05:-0.05]\nset xrange [-0.6:0.6]\nset size ratio -1\nset key bottom right\n"
          "set arrow from 0,-0.05 to 0,1.05 nohead dt 3 lc rgb '#888888'\nplot ";
  bool first = true;
  for (const PaperCase& c : kPaperCases) {
    const shooting::Equilibrium e = solver.solve(c.alpha, c.mode);
    std::ostringstream data;
    write_shape_csv(data, e);
    figure.data.push_back({case_name(c) + ".csv", data.str()});
    plot << (first ? "" : ", ") << "'" << case_name(c) << ".csv' using 3:2 with lines lw 2.5 title 'mode " << c.mode
         << ", alpha = " << c.alpha << "'";
    first = false;
    md << "| " << c.alpha << " | " << c.mode << " | " << format_number(PhysicalScales{}.omega_from_alpha(c.alpha), 6)
       << " | " << format_number(e.tau_free, 12) << " | " << format_number(e.y_free, 12) << " | "
       << format_number(e.x_free, 12) << " | " << format_number(e.t_top, 12) << " | "
       << format_number(e.phi_top_deg, 12) << " | " << format_number(e.top_tension, 12) << " |\n";
  }
  plot << "\n";
  figure.script = plot.str();
  output::render(out, figure);
  return md.str() + "\n![paper shapes](paper_shapes.png)\n\n";
}

// Silences a stage's stdout (its summary), since reproduce reports through report.md.
class StdoutSilencer {
 public:
  StdoutSilencer() : saved_(std::cout.rdbuf(nullptr)) {}
  ~StdoutSilencer() { std::cout.rdbuf(saved_); }
  StdoutSilencer(const StdoutSilencer&) = delete;
  StdoutSilencer& operator=(const StdoutSilencer&) = delete;

 private:
  std::streambuf* saved_;
};

// A failing stage fails the whole reproduction, naming the stage.
void run_stage(const std::string& name, int exit_code) {
  if (exit_code != 0) {
    throw ConvergenceError("reproduce: the " + name + " stage failed with exit code " + std::to_string(exit_code));
  }
}

std::string diagram_section(const fs::path& out, bool quiet) {
  DiagramOptions d;
  d.modes = "1-5";
  d.alpha_max = kDiagramAlphaMax;
  for (const PaperCase& c : kPaperCases) d.at.push_back(c.alpha);
  d.out = (out / "diagram").string();
  d.quiet = quiet;
  const StdoutSilencer silence;
  run_stage("diagram", run_diagram(d));
  return "## Bifurcation diagram\n\nModes 1-5 by pseudo-arclength continuation to alpha = 60 (mode 5 is born at "
         "alpha_5 = 55.73, beyond the paper's range of 50), branch points on the vertical state, the paper's two cases "
         "labelled ([branches.csv](diagram/branches.csv), "
         "[special_points.csv](diagram/special_points.csv)).\n\n![diagram](diagram/diagram.png)\n\n"
         "![shapes at the labelled points](diagram/shapes.png)\n\n";
}

std::string stability_section(const fs::path& out, bool quiet) {
  StabilityOptions s;
  s.modes = "1-5";
  s.alpha_max = kDiagramAlphaMax;
  s.out = (out / "stability").string();
  s.quiet = quiet;
  const StdoutSilencer silence;
  run_stage("stability", run_stability(s));
  return "## Modal stability (ANCF, 64 elements)\n\nEvery branch to alpha = 60 (as the diagram) and the paper's cases: number of "
         "unstable directions, eigenvalues, unstable eigenvectors ([report](stability/report.md), "
         "[stability.csv](stability/stability.csv)). Stable parts solid, unstable dashed.\n\n"
         "![stability diagram](stability/diagram_stability.png)\n\n![eigenvalues](stability/eigenvalues.png)\n\n"
         "![unstable eigenvectors](stability/unstable_modes.png)\n\n";
}

std::string simulation_section(const fs::path& out) {
  std::ostringstream md;
  md << "## Dynamics: the paper's Figs. 4 and 5\n\nDamped (gamma = 10 1/s) rotating-frame dynamics of the ANCF "
        "chain (E = 1e10 Pa) started at rest from the higher forms.\n\n";
  const StdoutSilencer silence;
  for (const PaperCase& c : kPaperCases) {
    const std::string folder = "simulation_mode" + std::to_string(c.mode);
    run_stage("simulation", run_simulate(paper_simulation(c.mode, (out / folder).string(), kSimulatedTime)));
    md << "### Form " << c.mode << ", omega = " << c.omega << " rad/s\n\n[summary.json](" << folder
       << "/summary.json)\n\n![frames](" << folder << "/frames.png)\n\n![history](" << folder << "/history.png)\n\n";
  }
  return md.str();
}

// The comparison data, read and checked before any work (InputError naming the file and the line): a
// file given with --data must be valid; the shipped example, the default, is absent when the binary runs
// away from its source tree, and the comparison is then skipped.
std::optional<std::string> checked_comparison_data(const ReproduceOptions& o) {
  if (!o.data && !fs::exists(HELICOSEIR_EXAMPLE_DATA)) return std::nullopt;
  const std::string path = o.data.value_or(HELICOSEIR_EXAMPLE_DATA);
  read_checked_data(path);
  return path;
}

std::string comparison_section(const fs::path& out, const std::optional<std::string>& data, bool quiet) {
  if (!data) {
    return "## Comparison with data\n\nSkipped: the shipped example data `" + std::string(HELICOSEIR_EXAMPLE_DATA) +
           "` is not there (give `--data FILE`).\n\n";
  }
  CompareOptions c;
  c.data = *data;
  c.out = (out / "comparison").string();
  c.quiet = quiet;
  const StdoutSilencer silence;
  run_stage("comparison", run_compare(c));
  return "## Comparison with data\n\nThe model against the points of `" + fs::path(*data).filename().string() +
         "` ([residuals.csv](comparison/residuals.csv)).\n\n![comparison](comparison/comparison.png)\n\n";
}


}  // namespace

int run_reproduce(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out;
  const std::optional<std::string> data = checked_comparison_data(o);
  ensure_writable_directory(out);
  OutputRun outputs(out);  // every stage's files are renamed together at the end
  const Progress progress(o.quiet);
  std::string report = "# helicoseir: the rotating chain of Yoo, Dmitrochenko and Pogorelov, reproduced\n\n"
                       "All values dimensionless (lengths / l, alpha = omega^2 l / g) unless units are given.\n\n";
  progress.update("critical values");
  report += critical_section(out);
  progress.update("paper cases");
  report += paper_shapes_section(out);
  progress.update("bifurcation diagram");
  report += diagram_section(out, true);
  progress.update("stability of every branch");
  report += stability_section(out, true);
  progress.update("simulations of the paper's Figs. 4 and 5");
  report += simulation_section(out);
  progress.update("comparison with data");
  report += comparison_section(out, data, true);
  write_file_atomically(out / "report.md", report);
  outputs.commit();
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "reproduce: results in " << out.string() << "/report.md (" << format_number(seconds, 3) << " s)\n";
  return 0;
}

void register_reproduce(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand("reproduce", "Run the paper end to end: tables, figures and report.md in one folder");
  cmd->add_option("--out", options->out, "output folder (created if needed)");
  cmd->add_option("--data", options->data, "comparison data CSV, checked before any work (default: the shipped example)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_reproduce(*options); }; });
}

}  // namespace helicoseir::cli
