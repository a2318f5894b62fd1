#include "cli/ReproduceCommand.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/Serialize.hpp"
#include "common/AtomicFile.hpp"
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

}  // namespace

int run_reproduce(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out;
  ensure_writable_directory(out);
  const Progress progress(o.quiet);
  std::string report = "# helicoseir: the rotating chain of Yoo, Dmitrochenko and Pogorelov, reproduced\n\n"
                       "All values dimensionless (lengths / l, alpha = omega^2 l / g) unless units are given.\n\n";
  progress.update("critical values");
  report += critical_section(out);
  progress.update("paper cases");
  report += paper_shapes_section(out);
  write_file_atomically(out / "report.md", report);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "reproduce: results in " << out.string() << "/report.md (" << format_number(seconds, 3) << " s)\n";
  return 0;
}

void register_reproduce(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand("reproduce", "Run the paper end to end: tables, figures and report.md in one folder");
  cmd->add_option("--out", options->out, "output folder (created if needed)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_reproduce(*options); }; });
}

}  // namespace helicoseir::cli
