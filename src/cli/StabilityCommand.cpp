#include "cli/StabilityCommand.hpp"

#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/DiagramCommand.hpp"
#include "cli/Serialize.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "linear/BesselLinearization.hpp"
#include "output/Figure.hpp"

namespace helicoseir::cli {

namespace {

struct PaperCase {
  double alpha;
  int mode;
};
// The paper's simulations (section 4): omega = 12 rad/s and 20 rad/s with l = 1 m, g = 9.81 m/s^2.
constexpr PaperCase kPaperCases[] = {{14.7, 2}, {40.8, 3}};

// Every option of `one` excludes every option of `other` (CLI11 reports "--a excludes --b").
void exclude_each_other(const std::vector<CLI::Option*>& one, const std::vector<CLI::Option*>& other) {
  for (CLI::Option* a : one) {
    for (CLI::Option* b : other) a->excludes(b);
  }
}

// Eigenvalues in SI (1/s^2): lambda g / l.
double si_eigenvalue(double lambda, const PhysicalScales& scales) { return lambda * scales.gravity / scales.length; }

// Oscillation frequency in Hz (lambda > 0) or divergence rate in 1/s (lambda < 0).
double frequency_hz(double lambda, const PhysicalScales& s) {
  return std::sqrt(std::max(0.0, si_eigenvalue(lambda, s))) / (2.0 * std::numbers::pi);
}
double growth_rate(double lambda, const PhysicalScales& s) { return std::sqrt(std::max(0.0, -si_eigenvalue(lambda, s))); }

nlohmann::ordered_json point_json(const ancf::EquilibriumStability& r, const StabilityOptions& o,
                                  const ancf::AnalysisOptions& analysis) {
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(r.alpha);
  j["mode"] = r.mode;
  j["elements"] = r.elements;
  j["axial_stiffness"] = round_significant(analysis.axial_stiffness);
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
  const PhysicalScales& s = o.input.scales;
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

int run_point(const StabilityOptions& o) {
  const ancf::AnalysisOptions analysis = analysis_options(o);
  const double alpha = o.input.resolved_alpha();
  const ancf::EquilibriumStability r = ancf::analyze_mode(alpha, *o.mode, analysis);
  // Locking of the default element is a numerical failure; with --pointwise-strain it is what was asked for.
  if (!o.pointwise_strain && r.locking_suspected) {
    throw ConvergenceError("the ANCF equilibrium at alpha = " + format_number(alpha, 6) + ", mode " +
                           std::to_string(*o.mode) + " with " + std::to_string(analysis.elements) +
                           " elements is not trustworthy: " + r.warnings.front());
  }
  for (const auto& w : r.warnings) std::cerr << "helicoseir: warning: " << w << '\n';
  const nlohmann::ordered_json j = point_json(r, o, analysis);
  if (o.json) {
    std::cout << dump(j);
  } else {
    for (const auto& [key, value] : j.items()) std::cout << key << " = " << value << '\n';
  }
  return 0;
}

std::string stability_csv(const std::vector<ancf::BranchStability>& branches, const StabilityOptions& o) {
  std::ostringstream out;
  out << "mode,alpha,omega_rad_s,y_free,y_free_shooting,unstable_count,inertia_unstable_count";
  for (int k = 1; k <= o.eigenvalues; ++k) out << ",lambda_" << k;
  out << ",min_tension,max_tension_error,flags\n";
  for (const auto& b : branches) {
    for (const auto& p : b.points) {
      out << p.mode << ',' << format_number(p.alpha) << ',' << format_number(o.input.scales.omega_from_alpha(p.alpha))
          << ',' << format_number(p.y_free) << ',' << format_number(p.y_free_shooting) << ','
          << p.modal.unstable_count << ',' << p.modal.inertia_unstable;
      for (int k = 0; k < o.eigenvalues; ++k) {
        out << ',';
        if (k < static_cast<int>(p.modal.eigenvalues.size())) out << format_number(p.modal.eigenvalues[k]);
      }
      out << ',' << format_number(p.min_tension) << ',' << format_number(p.max_tension_error) << ',' << flags(p)
          << '\n';
    }
  }
  return out.str();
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
                                 const StabilityOptions& o) {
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
  const int shown = std::min(o.eigenvalues, 4);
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
  const ancf::CableModel<2> model = ancf::make_model(r.alpha, analysis);
  const int unstable = r.modal.unstable_count;
  std::vector<std::vector<ancf::CableModel<2>::Point>> curves = {model.centerline(r.q, 4)};
  for (int k = 0; k < unstable; ++k) {
    Eigen::VectorXd v = r.modal.eigenvectors.col(k);
    double largest = 0.0;
    for (int node = 1; node <= model.elements(); ++node) largest = std::max(largest, v.segment<2>(4 * node - 2).norm());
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

std::string case_file(const PaperCase& c) {
  std::ostringstream s;
  s << "unstable_modes_alpha" << c.alpha << "_mode" << c.mode << ".csv";
  return s.str();
}

output::Figure unstable_modes_figure(const std::vector<ancf::EquilibriumStability>& cases,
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
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = case_file(kPaperCases[i]);
    f.data.push_back(unstable_shape_data(cases[i], analysis, file));
    s << "set title 'alpha = " << kPaperCases[i].alpha << ", mode " << kPaperCases[i].mode << "'\n"
      << "plot '" << file << "' using 2:1 with lines lw 2.5 lc 'black' title 'equilibrium'";
    for (int k = 1; k <= cases[i].modal.unstable_count; ++k) {
      s << ", '' using " << 2 * k + 2 << ":" << 2 * k + 1 << " with lines lw 1.8 dt 2 title 'unstable " << k
        << ", lambda = " << format_number(cases[i].modal.eigenvalues[k - 1], 4) << " g/l'";
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  f.script = s.str();
  return f;
}

std::string eigen_table(const ancf::EquilibriumStability& p, const StabilityOptions& o) {
  std::ostringstream s;
  s << "| k | lambda (g/l) | lambda (1/s^2) | frequency (Hz) | divergence rate (1/s) |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < p.modal.eigenvalues.size() && static_cast<int>(k) < o.eigenvalues; ++k) {
    const double v = p.modal.eigenvalues[k];
    s << "| " << k + 1 << " | " << format_number(v, 6) << " | " << format_number(si_eigenvalue(v, o.input.scales), 6)
      << " | " << (v > 0 ? format_number(frequency_hz(v, o.input.scales), 6) : "-") << " | "
      << (v < 0 ? format_number(growth_rate(v, o.input.scales), 6) : "-") << " |\n";
  }
  return s.str();
}

std::string report(const std::vector<ancf::BranchStability>& branches,
                   const std::vector<ancf::EquilibriumStability>& cases, const StabilityOptions& o,
                   const ancf::AnalysisOptions& analysis) {
  std::ostringstream s;
  s << "# Modal stability of the planar helicoseir (ANCF)\n\n"
    << analysis.elements << " elements, EA/(mu g l) = " << format_number(analysis.axial_stiffness, 6)
    << ", EI/(mu g l^3) = " << format_number(analysis.bending_stiffness, 6)
    << (analysis.discretization.strain_degree == ancf::Discretization::kPointwiseStrain
            ? ", pointwise Green strain (locking-prone)"
            : ", axial strain projected on linears per element")
    << "; SI values for l = " << format_number(o.input.scales.length, 6)
    << " m, g = " << format_number(o.input.scales.gravity, 6) << " m/s^2. "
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
      for (int n = 1; linear::critical_alpha(n) < b.points.back().alpha; ++n) {
        s << (n > 1 ? ", " : "") << format_number(linear::critical_alpha(n), 6);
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
      << format_number(o.input.scales.omega_from_alpha(b.points.back().alpha), 6) << " rad/s):\n\n"
      << eigen_table(b.points.back(), o) << '\n';
  }
  s << "## The paper's cases\n\n![unstable modes](unstable_modes.png)\n\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    s << "### alpha = " << kPaperCases[i].alpha << ", mode " << kPaperCases[i].mode << " (omega = "
      << format_number(o.input.scales.omega_from_alpha(kPaperCases[i].alpha), 6) << " rad/s): "
      << cases[i].modal.unstable_count << " unstable direction(s)\n\n"
      << eigen_table(cases[i], o) << "\nShapes: [" << case_file(kPaperCases[i]) << "](" << case_file(kPaperCases[i])
      << ").\n\n";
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

// Empty when every sweep point converged; else which did not, for the error that ends the command.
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

int run_sweep(const StabilityOptions& o) {
  const auto [first, last] = parse_mode_range(o.modes);
  ancf::SweepOptions sweep;
  sweep.modes.push_back(0);
  for (int m = first; m <= last; ++m) sweep.modes.push_back(m);
  sweep.alpha_max = o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max) : o.alpha_max;
  sweep.points = o.points;
  sweep.analysis = analysis_options(o);
  sweep.validate();
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const auto branches = ancf::sweep_stability(sweep, [&](const std::string& m) { progress.update(m); });
  progress.finish();
  write_stability_outputs(o.out, branches, o);
  outputs.commit();  // before the exit 3 for failed points: the sweep writes everything
  const std::string failed = failure_summary(branches, o.out);
  if (!failed.empty()) throw ConvergenceError(failed);
  return 0;
}

}  // namespace

int default_elements(double alpha) { return alpha > 100.0 ? 256 : 64; }

ancf::AnalysisOptions analysis_options(const StabilityOptions& o) {
  ancf::AnalysisOptions a;
  const double largest_alpha = o.mode      ? o.input.resolved_alpha()
                               : o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max)
                                             : o.alpha_max;
  a.elements = o.elements ? *o.elements : default_elements(largest_alpha);
  const double force = o.density ? *o.density * o.input.scales.gravity * o.input.scales.length : 1.0;
  a.axial_stiffness = o.ea / force;
  a.bending_stiffness = o.ei / (force * o.input.scales.length * o.input.scales.length);
  a.stability.eigenvalues = o.eigenvalues;
  a.shooting.accuracy = o.accuracy;
  if (o.pointwise_strain) a.discretization.strain_degree = ancf::Discretization::kPointwiseStrain;
  a.validate();
  return a;
}

void write_stability_outputs(const std::string& dir, const std::vector<ancf::BranchStability>& branches,
                             const StabilityOptions& o) {
  const ancf::AnalysisOptions analysis = analysis_options(o);
  std::vector<ancf::EquilibriumStability> cases;
  for (const PaperCase& c : kPaperCases) cases.push_back(ancf::analyze_mode(c.alpha, c.mode, analysis));
  const std::string csv = stability_csv(branches, o);
  output::render(dir, {eigenvalue_figure(branches, csv, o), diagram_figure(branches),
                       unstable_modes_figure(cases, analysis)});
  write_file_atomically(std::filesystem::path(dir) / "report.md", report(branches, cases, o, analysis));
}

int run_stability(const StabilityOptions& o) {
  if (o.mode.has_value() == !o.modes.empty()) {
    throw InputError("give either --mode N (one equilibrium, with --alpha or --omega) or --modes N-M (a sweep "
                     "to --alpha-max)");
  }
  return o.mode ? run_point(o) : run_sweep(o);
}

void register_stability(CLI::App& app, Action& action) {
  auto o = std::make_shared<StabilityOptions>();
  auto* cmd = app.add_subcommand(
      "stability",
      "Modal stability of planar equilibria from the ANCF cable: statics by Newton, lowest eigenvalues of "
      "K v = lambda M v (one point with --mode, or a sweep over --modes to --alpha-max)");
  o->input.add_options(cmd);
  auto* mode = cmd->add_option("--mode", o->mode, "one equilibrium: mode n >= 1, or 0 for the vertical state")
                   ->transform(integer_in(0, 50));
  auto* modes =
      cmd->add_option("--modes", o->modes, "sweep: modes 'N' or 'N-M' (the vertical state is always included)")
          ->check(mode_range(1, 50));
  auto* alpha_max =
      cmd->add_option("--alpha-max", o->alpha_max, "sweep: largest alpha, 0 < alpha-max <= 1e4 (default 50)")
          ->transform(number_in(0.0, kMaxAlpha, "0 < alpha-max <= 1e4"));
  auto* omega_max = cmd->add_option("--omega-max", o->omega_max,
                                    "sweep: largest omega in rad/s (> 0), with --length, --gravity")
                        ->transform(kPositive);
  alpha_max->excludes(omega_max);
  auto* points = cmd->add_option("--points", o->points, "sweep: points per branch, 1 to 10000 (default 50)")
                     ->transform(integer_in(1, 10000));
  cmd->add_option("--elements", o->elements, "ANCF elements, 1 to 100000 (default 64; 256 above alpha = 100, where high modes turn sharply)")->transform(integer_in(1, 100000));
  cmd->add_option("--ea", o->ea, "axial stiffness EA/(mu g l), default 1e6; EA in N with --density")->transform(kPositive);
  cmd->add_option("--accuracy", o->accuracy,
                  "relative accuracy of the shooting seed's y_free, else exit 3 (default 1e-8); it matters only "
                  "within about 1e-7 (relative) above alpha_n, where y_free inherits the rounding of alpha")
      ->transform(number_in(0.0, 1.0, "0 < accuracy <= 1"));
  cmd->add_option("--ei", o->ei, "bending stiffness EI/(mu g l^3), default 0; EI in N m^2 with --density")
      ->transform(number_at_least(0.0, ">= 0"));
  cmd->add_option("--density", o->density, "linear density mu in kg/m: --ea and --ei become SI")->transform(kPositive);
  cmd->add_option("--eigenvalues", o->eigenvalues, "lowest eigenvalues reported, 1 to 50 (default 6)")
      ->transform(integer_in(1, 50));
  cmd->add_flag("--pointwise-strain", o->pointwise_strain,
                "use the plain Green strain with exact integration (locks at high EA; for comparison)");
  auto* json =
      cmd->add_flag("--json", o->json, "one point: print one JSON object (eigenvalues in g/l, SI under \"si\")");
  auto* out = cmd->add_option("--out", o->out, "sweep: output folder, created if needed (default .)");
  // An option of the other form would be silently ignored: refuse it instead.
  exclude_each_other({mode, cmd->get_option("--alpha"), cmd->get_option("--omega"), json},
                     {modes, alpha_max, omega_max, points, out});
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
  cmd->callback([o, &action] { action = [o] { return run_stability(*o); }; });
}

}  // namespace helicoseir::cli
