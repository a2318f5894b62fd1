#include "report/SimulationReport.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "output/Figure.hpp"
#include "report/Json.hpp"

namespace helicoseir::report {

namespace {
constexpr int kPointsPerElement = 4;       // centerline resolution in the CSV and figures
constexpr double kGifInterval = 0.02;      // s between animation frames
constexpr std::size_t kMaxOverlaid = 201;  // positions in frames.png (10 s at the default 0.05 s)
constexpr std::size_t kMaxGifFrames = 501; // frames of animation.gif (10 s at 0.02 s)

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(round_significant(v)) : nlohmann::ordered_json(nullptr);
}

// Centerline of every `every`-th kept configuration; two blank lines end each, so that gnuplot sees one
// data set per time (`index k`).
std::string centerline_csv(const dynamics::ChainSimulation& r, std::size_t every) {
  const auto& model = *r.model;
  std::ostringstream out;
  out << "t_s,p_m,x_m,y_m\n";
  const double dp = model.element_length() / kPointsPerElement;
  for (std::size_t k = 0; k < r.configurations.size(); k += every) {
    const auto& c = r.configurations[k];
    const auto points = model.centerline(c.q, kPointsPerElement);
    for (std::size_t i = 0; i < points.size(); ++i) {
      out << format_number(c.t) << ',' << format_number(dp * static_cast<double>(i)) << ','
          << format_number(points[i][0]) << ',' << format_number(points[i][1]) << '\n';
    }
    out << "\n\n";
  }
  return out.str();
}

std::string title(const dynamics::ChainSimulationOptions& run) {
  std::ostringstream t;
  t << "form " << run.mode << " at omega = " << format_number(run.cable.omega, 4) << " rad/s (alpha = "
    << format_number(run.cable.alpha(), 4) << "), gamma = " << format_number(run.damping, 4) << " 1/s";
  return t.str();
}

// Paper Figs. 4 and 5: positions overlaid, x down, y across, coloured by time.
output::Figure frames_figure(const std::string& data, const std::string& caption) {
  output::Figure f;
  f.name = "frames";
  f.data = {{"frames.csv", data}};
  f.width = 1000;
  f.height = 750;
  f.script = "set title '" + caption + "' noenhanced\n"
             "set xlabel 'y, distance from the rotation axis (m)'\n"
             "set ylabel 'x, depth below the fixed top (m)'\n"
             "set yrange [*:*] reverse\n"
             "set size ratio -1\n"
             "set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\n"
             "set cblabel 't (s)'\n"
             "set palette defined (0 '#1f3a93', 0.5 '#2ca25f', 1 '#e6550d')\n"
             "set key off\n"
             "plot 'frames.csv' using 4:3:1 with lines lw 1.5 lc palette\n";
  return f;
}

output::Figure history_figure(const std::string& data, const std::string& caption, double y_mode1) {
  output::Figure f;
  f.name = "history";
  f.data = {{"history.csv", data}};
  f.height = 800;
  std::ostringstream s;
  s << "set multiplot layout 2,1 title '" << caption << "' noenhanced\n"
    << "set xlabel 't (s)'\nset ylabel 'free-end radius y (m)'\n"
    << "set key right center noenhanced\nset yrange [-1.15 * " << format_number(y_mode1) << ":1.15 * "
    << format_number(y_mode1) << "]\n"
    << "plot 'history.csv' using 1:3 with lines lw 2 title 'free end', " << format_number(y_mode1)
    << " with lines dt 2 lc rgb '#888888' title 'first-form statics +-y_free', " << format_number(-y_mode1)
    << " with lines dt 2 lc rgb '#888888' notitle\n"
    << "set ylabel 'rotating-frame energy (J)'\nset key top right\nset yrange [*:*]\n"
    << "plot 'history.csv' using 1:4 with lines lw 2 lc rgb '#e6550d' title 'kinetic + potential'\n"
    << "unset multiplot\n";
  f.script = s.str();
  return f;
}

// animation.gif: one frame per data block of animation.csv.
output::Figure animation_figure(const std::string& data, std::size_t frames, double frame_interval,
                                const std::string& caption, double reach) {
  std::ostringstream s;
  s << "set key off\nset size ratio -1\n"
    << "set xlabel 'y (m)'\nset ylabel 'x (m)'\n"
    << "set xrange [" << -reach << ":" << reach << "]\nset yrange [" << reach << ":-0.05]\n"
    << "do for [k=0:" << frames - 1 << "] {\n"
    << "  set title sprintf('" << caption << "\\nt = %.2f s', k * " << frame_interval << ") noenhanced\n"
    << "  plot 'animation.csv' index k using 4:3 with linespoints lw 2 pt 7 ps 0.4 lc rgb '#1f3a93'\n}\n";
  output::Figure f{"animation", s.str(), {{"animation.csv", data}}};
  f.width = 600;
  f.height = 700;
  return f;
}

}  // namespace

dynamics::ChainSimulationOptions paper_simulation(const chain::PaperCase& c, double duration) {
  dynamics::ChainSimulationOptions o = dynamics::paper_case(c.mode);
  o.duration = duration;
  return o;
}

nlohmann::ordered_json simulation_summary(const dynamics::ChainSimulationOptions& run,
                                          const dynamics::ChainSimulation& r) {
  const double relative = std::abs(std::abs(r.y_free_final) - r.y_free_mode1) / r.y_free_mode1;
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(run.cable.alpha());
  j["omega_rad_s"] = round_significant(run.cable.omega);
  j["start_mode"] = run.mode;
  j["elements"] = run.elements;
  j["time_s"] = round_significant(run.duration);
  j["damping_1_s"] = round_significant(run.damping);
  j["perturbation"] = round_significant(run.perturbation);
  j["density_kg_m"] = round_significant(run.cable.density);
  j["ea_N"] = round_significant(run.cable.axial_stiffness);
  j["ea_over_mu_g_l"] =
      round_significant(run.cable.axial_stiffness / (run.cable.density * run.cable.gravity * run.cable.length));
  j["final_mode"] = r.final_mode;
  j["y_free_final"] = round_significant(r.y_free_final);
  j["y_free_mode1"] = round_significant(r.y_free_mode1);
  j["y_free_relative_difference"] = round_significant(relative);
  j["y_free_start_equilibrium"] = round_significant(r.y_free_start_equilibrium);
  j["unstable_directions"] = r.unstable_directions;
  j["lowest_eigenvalue_1_s2"] = round_significant(r.lowest_eigenvalue);
  j["growth_rate_predicted"] = number_or_null(r.growth_rate_predicted);
  j["growth_rate_measured"] = number_or_null(r.growth_rate_measured);
  j["steps"] = r.stats.steps;
  j["rejected_steps"] = r.stats.rejected_steps;
  j["newton_iterations"] = r.stats.newton_iterations;
  j["smallest_step_s"] = round_significant(r.stats.smallest_step);
  j["largest_step_s"] = round_significant(r.stats.largest_step);
  // Timings differ between runs; they are the only fields that are not reproducible byte for byte.
  j["wall_seconds"] = round_significant(r.wall_seconds, 3);
  j["setup_seconds"] = round_significant(r.setup_seconds, 3);
  j["real_time_factor"] = round_significant(run.duration / r.wall_seconds, 3);
  return j;
}

std::string history_csv(const dynamics::ChainSimulation& r) {
  std::ostringstream out;
  out << "t_s,x_free_m,y_free_m,energy_J,unstable_amplitude\n";
  for (const auto& s : r.samples) {
    out << format_number(s.t) << ',' << format_number(s.x_free) << ',' << format_number(s.y_free) << ','
        << format_number(s.energy) << ',' << format_number(s.unstable_amplitude) << '\n';
  }
  return out.str();
}

Thinned thin(const dynamics::ChainSimulation& r, double sample_interval, const std::string& file,
             double wanted_interval, std::size_t limit) {
  const double kept_interval = sample_interval * static_cast<double>(r.configuration_stride);
  const std::size_t kept = r.configurations.size();
  Thinned t;
  t.every = dynamics::thinning_stride(kept, wanted_interval / kept_interval, limit);
  t.frames = dynamics::thinned_count(kept, t.every);
  t.interval = kept_interval * static_cast<double>(t.every);
  const double asked = sample_interval * std::max(1.0, std::round(wanted_interval / sample_interval));
  if (t.frames > 1 && t.interval > asked * (1.0 + 1e-9)) {
    std::ostringstream note;
    note << file << " shows " << t.frames << " positions " << format_number(t.interval, 3) << " s apart, not "
         << format_number(asked, 3) << " s: the limit is " << limit << " positions";
    t.note = note.str();
  }
  return t;
}

SimulationFiles write_simulation_outputs(const std::filesystem::path& dir, const dynamics::ChainSimulationOptions& run,
                                         const dynamics::ChainSimulation& r,
                                         const SimulationReportSettings& settings) {
  SimulationFiles files{simulation_summary(run, r), {}};
  const auto thinned = [&](const std::string& file, double wanted_interval, std::size_t limit) {
    Thinned t = thin(r, run.sample_interval, file, wanted_interval, limit);
    if (!t.note.empty()) files.notes.push_back(t.note);
    return t;
  };
  write_file_atomically(dir / "summary.json", dump(files.summary));
  const Thinned trajectory =
      thinned("trajectory.csv", run.sample_interval, dynamics::estimate_work(run).max_configurations);
  write_file_atomically(dir / "trajectory.csv", centerline_csv(r, trajectory.every));
  const std::string caption = title(run);
  const Thinned frames = thinned("frames.png", settings.frame_interval, kMaxOverlaid);
  output::render(dir, {frames_figure(centerline_csv(r, frames.every), caption),
                       history_figure(history_csv(r), caption, r.y_free_mode1)});
  if (settings.gif) {
    const Thinned gif = thinned("animation.gif", kGifInterval, kMaxGifFrames);
    output::render_animation(
        dir, animation_figure(centerline_csv(r, gif.every), gif.frames, gif.interval, caption, 1.05 * run.cable.length),
        5);
  }
  return files;
}

}  // namespace helicoseir::report
