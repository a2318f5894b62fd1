#include "report/SimulationReport.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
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
// Time order readable in print and by colour-blind readers: viridis's stops (this gnuplot has no named palette).
constexpr const char* kTimePalette =
    "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n";

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(round_significant(v)) : nlohmann::ordered_json(nullptr);
}

// Centerline of every `every`-th kept configuration; two blank lines end each, so that gnuplot sees one
// data set per time (`index k`). In space a z column follows y.
// Only the configurations at times in [from, to] when given.
template <class Result>
std::string centerline_csv(const Result& r, std::size_t every, double from = -std::numeric_limits<double>::infinity(),
                           double to = std::numeric_limits<double>::infinity()) {
  const auto& model = *r.model;
  constexpr int kDim = std::decay_t<decltype(model)>::kDimension;
  std::ostringstream out;
  out << (kDim == 2 ? "t_s,p_m,x_m,y_m\n" : "t_s,p_m,x_m,y_m,z_m\n");
  const double dp = model.element_length() / kPointsPerElement;
  for (std::size_t k = 0; k < r.configurations.size(); k += every) {
    const auto& c = r.configurations[k];
    if (c.t < from || c.t > to) continue;
    const auto points = model.centerline(c.q, kPointsPerElement);
    for (std::size_t i = 0; i < points.size(); ++i) {
      out << format_number(c.t) << ',' << format_number(dp * static_cast<double>(i));
      for (int d = 0; d < kDim; ++d) out << ',' << format_number(points[i][d]);
      out << '\n';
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

// A gnuplot double-quoted title of two lines (single quotes would print the \n); the captions built here
// hold no double quote or backslash.
std::string two_line_title(const std::string& first, const std::string& second) {
  return "\"" + first + "\\n" + second + "\"";
}

// The stretch of a run its frames colour: from the first sample at which the chain has left its start form
// (`distance` at the start of the growth fit) to the first after which its free-end radius stays within 1%
// of the first form's; the whole run when it never leaves or never settles.
struct Transient {
  double begin = 0.0, end = 0.0;
};

template <class Samples, class Distance, class Radius>
Transient transient_of(const Samples& samples, double fit_lower, double y_free_mode1, Distance distance,
                       Radius radius) {
  Transient w{samples.front().t, samples.back().t};
  std::size_t k = 0;
  while (k < samples.size() && distance(samples[k]) < fit_lower) ++k;
  if (k == samples.size()) return w;
  w.begin = samples[k].t;
  for (std::size_t j = samples.size(); j-- > k;) {
    if (std::abs(radius(samples[j]) - y_free_mode1) > 0.01 * y_free_mode1) {
      w.end = j + 1 < samples.size() ? samples[j + 1].t : samples[j].t;
      break;
    }
  }
  if (w.end <= w.begin) w.end = samples.back().t;
  return w;
}

Transient transient_of(const dynamics::ChainSimulation& r) {
  return transient_of(
      r.samples, r.fit_lower, r.y_free_mode1, [](const auto& p) { return std::abs(p.unstable_amplitude); },
      [](const auto& p) { return std::abs(p.y_free); });
}

Transient transient_of(const dynamics::SpatialSimulation& r) {
  return transient_of(
      r.samples, r.fit_lower, r.y_free_mode1, [](const auto& p) { return p.distance; },
      [](const auto& p) { return std::hypot(p.y_free, p.z_free); });
}

std::string time_colours(const Transient& w) {
  return std::string("set cblabel 't (s)'\n") + kTimePalette + "set cbrange [" + format_number(w.begin) + ":" +
         format_number(std::max(w.end, w.begin + 1e-9)) + "]\n";
}

// Paper Figs. 4 and 5: positions overlaid, x down, y across, coloured by time over the transient.
output::Figure frames_figure(const std::string& data, const std::string& caption, const Transient& w) {
  output::Figure f;
  f.name = "frames";
  f.data = {{"frames.csv", data}};
  f.width = 1000;
  f.height = 750;
  f.script = "set title " +
             two_line_title(caption, "frames from t = " + format_number(w.begin, 3) + " to " +
                                         format_number(w.end, 3) + " s, coloured by time") +
             " noenhanced\n"
             "set xlabel 'y, distance from the rotation axis (m)'\n"
             "set ylabel 'x, depth below the fixed top (m)'\n"
             "set yrange [*:*] reverse\n"
             "set size ratio -1\n"
             "set offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\n" +
             time_colours(w) +
             "set key off\n"
             "plot 'frames.csv' using 4:3:1 with lines lw 1.5 lc palette\n";
  return f;
}

// The free end's signed coordinate; the amplitude along the unstable eigenvector on a log scale, where the
// growth is exponential, with the fit window and the predicted rate; the energy.
output::Figure history_figure(const std::string& data, const std::string& caption,
                              const dynamics::ChainSimulation& r) {
  const std::string y1 = format_number(r.y_free_mode1);
  const double a0 = std::abs(r.samples.front().unstable_amplitude);
  // The range spans every nonzero amplitude and the fit window: a start at the equilibrium itself (--perturb 0)
  // stays at round-off, far below the window, and must still be drawn.
  double a_min = r.fit_lower, a_max = r.fit_upper;
  for (const auto& p : r.samples) {
    const double a = std::abs(p.unstable_amplitude);
    if (a > 0.0) a_min = std::min(a_min, a);
    a_max = std::max(a_max, a);
  }
  std::ostringstream s;
  s << "set multiplot layout 3,1 title '" << caption << "' noenhanced\n"
    << "set lmargin 12\nset rmargin 36\nset xlabel 't (s)'\nset key outside right top noenhanced\n"
    << "set ylabel 'free end y (m), signed'\nset yrange [-1.15 * " << y1 << ":1.15 * " << y1 << "]\n"
    << "plot 'history.csv' using 1:3 with lines lw 2 title 'free end', " << y1
    << " with lines dt 2 lc rgb '#888888' title 'first form, +-y_free', -" << y1
    << " with lines dt 2 lc rgb '#888888' notitle\n"
    << "set logscale y\nset format y '10^{%L}'\nset ylabel 'unstable amplitude / l'\n"
    << "set yrange [" << format_number(0.5 * a_min) << ":"
    << format_number(2.0 * a_max) << "]\n"
    << "plot 'history.csv' using 1:($5 == 0 ? NaN : abs($5)) with lines lw 2 lc rgb '#1f77b4' "
    << "title 'along the unstable eigenvector', " << format_number(r.fit_lower)
    << " with lines dt 3 lc rgb '#888888' title 'fit window', " << format_number(r.fit_upper)
    << " with lines dt 3 lc rgb '#888888' notitle";
  if (std::isfinite(r.growth_rate_predicted) && a0 > 0.0) {
    s << ", " << format_number(a0) << "*exp(" << format_number(r.growth_rate_predicted)
      << "*x) with lines dt 2 lw 1.5 lc rgb '#d62728' title 'linear prediction, rate "
      << format_number(r.growth_rate_predicted, 4) << " 1/s'";
  }
  s << "\nunset logscale y\nset format y '%g'\nset yrange [*:*]\nset ylabel 'energy (J)'\n"
    << "plot 'history.csv' using 1:4 with lines lw 2 lc rgb '#e6550d' title 'rotating frame, kinetic + potential'\n"
    << "unset multiplot\n";
  output::Figure f{"history", s.str(), {{"history.csv", data}}};
  f.width = 1100;
  f.height = 1100;
  return f;
}

// animation.gif: one frame per data block of animation.csv, in the square the chain can reach from its top
// (it whips above the top in a runaway), so that no frame is clipped.
output::Figure animation_figure(const std::string& data, std::size_t frames, double frame_interval,
                                const std::string& caption, double reach) {
  std::ostringstream s;
  s << "set key off\nset size ratio -1\n"
    << "set xlabel 'y, distance from the axis (m)'\nset ylabel 'x, depth below the top (m)'\n"
    << "set xrange [" << -reach << ":" << reach << "]\nset yrange [" << reach << ":" << -reach << "]\n"
    << "do for [k=0:" << frames - 1 << "] {\n"
    // Double quotes: gnuplot turns \n into a line break only there (in single quotes it is printed as is).
    << "  set title sprintf(\"" << caption << "\\nt = %.2f s\", k * " << frame_interval << ") noenhanced\n"
    << "  plot 'animation.csv' index k using 4:3 with linespoints lw 2 pt 7 ps 0.4 lc rgb '#1f3a93'\n}\n";
  output::Figure f{"animation", s.str(), {{"animation.csv", data}}};
  f.width = 600;
  f.height = 700;
  return f;
}


std::string space_title(const dynamics::SpatialSimulationOptions& o) {
  std::ostringstream t;
  t << title(o.run) << ", in space, ";
  if (o.start == dynamics::SpatialStart::Rest) {
    t << "start at rest";
  } else {
    t << "start " << format_number(o.run.perturbation.value_or(0.0), 3) << " l along "
      << (o.start == dynamics::SpatialStart::OutOfPlane ? "the lowest out-of-plane mode"
                                                         : "eigenvector " + std::to_string(o.eigenvector));
  }
  return t.str();
}

std::string start_name(const dynamics::SpatialSimulationOptions& o) {
  switch (o.start) {
    case dynamics::SpatialStart::Rest: return "rest";
    case dynamics::SpatialStart::OutOfPlane: return "out_of_plane";
    case dynamics::SpatialStart::Eigenvector: return "eigenvector " + std::to_string(o.eigenvector);
  }
  return "";
}

// The free end seen from above, in the plane normal to the axis (the rotating frame's y-z plane), coloured
// by time, with the start form's free end and the first form's circle.
output::Figure top_view_figure(const std::string& history, const std::string& caption,
                               const dynamics::SpatialSimulation& r, const Transient& w) {
  std::ostringstream s;
  s << "set title " << two_line_title(caption, "free end seen from above (rotating frame)") << " noenhanced\n"
    << "set xlabel 'y, in the plane of the start form (m)'\nset ylabel 'z, out of that plane (m)'\n"
    << "set size ratio -1\nset key outside bottom center horizontal noenhanced\nset bmargin 7\n"
    << time_colours(w)
    << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
    << "set parametric\nset trange [0:2*pi]\n"
    << "plot 'history.csv' using 3:4:1 with lines lw 1.5 lc palette title 'free end', "
    << format_number(r.y_free_start_equilibrium) << ", 0 with points pt 7 ps 1.5 lc rgb '#d62728' "
    << "title 'start form (equilibrium)'";
  // The first form's circle only when the free end goes that far: otherwise it would shrink a small orbit
  // to a dot.
  if (std::any_of(r.samples.begin(), r.samples.end(),
                  [&](const auto& p) { return std::hypot(p.y_free, p.z_free) > 0.5 * r.y_free_mode1; })) {
    s << ", " << format_number(r.y_free_mode1) << "*cos(t), " << format_number(r.y_free_mode1)
      << "*sin(t) with lines dt 2 lc rgb '#555555' title 'first form, any turn'";
  }
  s << "\n";
  output::Figure f{"top_view", s.str(), {{"history.csv", history}}};
  f.width = 900;
  f.height = 900;
  return f;
}

// Side views of the frames in the transient, x down against y and against z, coloured by time over it.
output::Figure side_views_figure(const std::string& frames, const std::string& caption, const Transient& w,
                                 double length) {
  std::ostringstream s;
  s << "set multiplot layout 1,2 title "
    << two_line_title(caption, "frames from t = " + format_number(w.begin, 3) + " to " + format_number(w.end, 3) +
                                   " s, coloured by time")
    << " noenhanced\n"
    << "set yrange [" << format_number(1.05 * length) << ":-0.05] \nset ylabel 'x, depth below the top (m)'\n"
    << "set xrange [" << format_number(-1.05 * length) << ":" << format_number(1.05 * length) << "]\n"
    << "set size ratio -1\nset key off\n" << time_colours(w)
    << "set xlabel 'y, in the plane of the start form (m)'\n"
    << "plot 'frames.csv' using 4:3:1 with lines lw 1.2 lc palette\n"
    << "set xlabel 'z, out of that plane (m)'\n"
    << "plot 'frames.csv' using 5:3:1 with lines lw 1.2 lc palette\n"
    << "unset multiplot\n";
  output::Figure f{"frames", s.str(), {{"frames.csv", frames}}};
  f.width = 1400;
  f.height = 650;
  return f;
}

// The free end's radius and z; the distance from the start form's orbit on a log scale, where the growth
// is exponential, with the predicted rate and the fit window; the energy's relative drift.
output::Figure space_history_figure(const std::string& history, const std::string& caption,
                                    const dynamics::SpatialSimulation& r) {
  std::ostringstream s;
  s << "set multiplot layout 3,1 title '" << caption << "' noenhanced\n"
    << "set lmargin 12\nset rmargin 36\nset xlabel 't (s)'\nset key outside right top noenhanced\n"
    << "set xrange [" << format_number(r.samples.front().t) << ":" << format_number(r.samples.back().t) << "]\n"
    << "set ylabel 'free end (m)'\n"
    << "plot 'history.csv' using 1:5 with lines lw 2 lc rgb '#1f77b4' title 'distance from the axis', "
    << "'' using 1:4 with lines lw 1.5 lc rgb '#ff7f0e' title 'z, out of plane', "
    << format_number(r.y_free_mode1) << " with lines dt 2 lc rgb '#555555' title 'first form'\n"
    << "set logscale y\nset format y '10^{%L}'\nset ylabel 'distance / l'\n"
    << "set yrange [" << format_number(0.5 * std::min(r.initial_distance, r.fit_lower)) << ":"
    << format_number(2.0 * std::max(r.max_distance, r.fit_upper)) << "]\n";
  const bool predicted = std::isfinite(r.growth_rate_predicted);
  s << "plot 'history.csv' using 1:7 with lines lw 2 lc rgb '#1f77b4' title 'from the start form (orbit)', "
    << format_number(r.fit_lower) << " with lines dt 3 lc rgb '#888888' title 'fit window', "
    << format_number(r.fit_upper) << " with lines dt 3 lc rgb '#888888' notitle";
  if (predicted) {
    s << ", " << format_number(r.initial_distance) << "*exp(" << format_number(r.growth_rate_predicted)
      << "*x) with lines dt 2 lw 1.5 lc rgb '#d62728' title 'linear prediction, rate "
      << format_number(r.growth_rate_predicted, 4) << " 1/s'";
  }
  s << "\nunset logscale y\nset format y '%g'\nset yrange [*:*]\nset ylabel '(E - E_0) / |E_0|'\n"
    << "plot 'history.csv' using 1:(($6 - " << format_number(r.samples.front().energy) << ") / "
    << format_number(std::abs(r.samples.front().energy)) << ") with lines lw 1.5 lc rgb '#2ca02c' "
    << "title 'rotating-frame energy'\nunset multiplot\n";
  output::Figure f{"history", s.str(), {{"history.csv", history}}};
  f.width = 1100;
  f.height = 1100;
  return f;
}

// animation.gif: the chain in a perspective view, one frame per data block, the range fixed to the chain's
// reach so that nothing is clipped.
output::Figure space_animation_figure(const std::string& data, std::size_t frames, double frame_interval,
                                      const std::string& caption, double reach) {
  std::ostringstream s;
  s << "set key off\nset view 70, 30, 1, 1\nset view equal xyz\nset xyplane 0\n"
    << "set xlabel 'y (m)'\nset ylabel 'z (m)'\nset zlabel 'x (m)' rotate\n"
    << "set xrange [" << -reach << ":" << reach << "]\nset yrange [" << -reach << ":" << reach << "]\n"
    << "set zrange [" << reach << ":-0.05]\nset tmargin 4\n"
    << "do for [k=0:" << frames - 1 << "] {\n"
    << "  set title sprintf(\"" << caption << "\\nt = %.2f s\", k * " << frame_interval << ") noenhanced\n"
    << "  splot 'animation.csv' index k using 4:5:3 with linespoints lw 2 pt 7 ps 0.4 lc rgb '#1f3a93'\n}\n";
  output::Figure f{"animation", s.str(), {{"animation.csv", data}}};
  f.width = 800;
  f.height = 800;
  return f;
}

// The run's inputs, first in every summary.json.
nlohmann::ordered_json run_keys(const dynamics::ChainSimulationOptions& run) {
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(run.cable.alpha());
  j["omega_rad_s"] = round_significant(run.cable.omega);
  j["start_mode"] = run.mode;
  j["elements"] = run.elements;
  j["time_s"] = round_significant(run.duration);
  j["damping_1_s"] = round_significant(run.damping);
  j["perturbation"] = run.perturbation ? nlohmann::ordered_json(round_significant(*run.perturbation)) : nullptr;
  j["density_kg_m"] = round_significant(run.cable.density);
  j["ea_N"] = round_significant(run.cable.axial_stiffness);
  return j;
}

void add_stats(nlohmann::ordered_json& j, const dynamics::IntegrationStats& stats) {
  j["steps"] = stats.steps;
  j["rejected_steps"] = stats.rejected_steps;
  j["newton_iterations"] = stats.newton_iterations;
  j["smallest_step_s"] = round_significant(stats.smallest_step);
  j["largest_step_s"] = round_significant(stats.largest_step);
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
  nlohmann::ordered_json j = run_keys(run);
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
  add_stats(j, r.stats);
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

template <class Result>
Thinned thin(const Result& r, double sample_interval, const std::string& file, double wanted_interval,
             std::size_t limit) {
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

template Thinned thin(const dynamics::ChainSimulation&, double, const std::string&, double, std::size_t);
template Thinned thin(const dynamics::SpatialSimulation&, double, const std::string&, double, std::size_t);

void SimulationFiles::add_figures(const std::filesystem::path& dir, const std::vector<output::Figure>& figures) {
  for (const std::string& name : output::written_files(figures, output::render(dir, figures))) written.push_back(name);
}

void SimulationFiles::add_animation(const std::filesystem::path& dir, const output::Figure& animation, int delay) {
  for (const output::DataFile& d : animation.data) written.push_back(d.name);
  written.push_back(animation.name + ".gp");
  if (output::render_animation(dir, animation, delay)) written.push_back(animation.name + ".gif");
}

SimulationFiles write_simulation_outputs(const std::filesystem::path& dir, const dynamics::ChainSimulationOptions& run,
                                         const dynamics::ChainSimulation& r,
                                         const SimulationReportSettings& settings) {
  SimulationFiles files{simulation_summary(run, r), {}, {"summary.json", "timing.json", "trajectory.csv"}};
  const auto thinned = [&](const std::string& file, double wanted_interval, std::size_t limit) {
    Thinned t = thin(r, run.sample_interval, file, wanted_interval, limit);
    if (!t.note.empty()) files.notes.push_back(t.note);
    return t;
  };
  write_file_atomically(dir / "summary.json", dump(files.summary));
  write_file_atomically(dir / "timing.json", dump(timing_summary(run.duration, r.wall_seconds, r.setup_seconds)));
  const Thinned trajectory =
      thinned("trajectory.csv", run.sample_interval, dynamics::estimate_work(run).max_configurations);
  write_file_atomically(dir / "trajectory.csv", centerline_csv(r, trajectory.every));
  const std::string caption = title(run);
  const Thinned frames = thinned("frames.png", settings.frame_interval, kMaxOverlaid);
  const Transient window = transient_of(r);
  files.add_figures(dir, {frames_figure(centerline_csv(r, frames.every, window.begin, window.end), caption, window),
                          history_figure(history_csv(r), caption, r)});
  if (settings.gif) {
    const Thinned gif = thinned("animation.gif", kGifInterval, kMaxGifFrames);
    files.add_animation(
        dir, animation_figure(centerline_csv(r, gif.every), gif.frames, gif.interval, caption, 1.05 * run.cable.length),
        5);
  }
  return files;
}


nlohmann::ordered_json timing_summary(double duration, double wall_seconds, double setup_seconds) {
  nlohmann::ordered_json j;
  j["wall_seconds"] = round_significant(wall_seconds, 3);
  j["setup_seconds"] = round_significant(setup_seconds, 3);
  j["real_time_factor"] = round_significant(duration / wall_seconds, 3);
  return j;
}

nlohmann::ordered_json spatial_summary(const dynamics::SpatialSimulationOptions& options,
                                       const dynamics::SpatialSimulation& r) {
  const dynamics::ChainSimulationOptions& run = options.run;
  nlohmann::ordered_json j = run_keys(run);
  j["dimension"] = 3;
  j["start"] = start_name(options);
  j["scheme"] = r.scheme == dynamics::Scheme::Midpoint ? "midpoint" : "generalized_alpha";
  j["handover_s"] = number_or_null(r.handover_time);
  j["final_mode"] = r.final_mode;
  j["y_free_final"] = round_significant(r.y_free_final);
  j["y_free_mode1"] = round_significant(r.y_free_mode1);
  j["y_free_start_equilibrium"] = round_significant(r.y_free_start_equilibrium);
  j["max_out_of_plane"] = round_significant(r.max_out_of_plane);
  j["initial_distance"] = round_significant(r.initial_distance);
  j["max_distance"] = round_significant(r.max_distance);
  j["unstable_eigenvalues"] = r.prediction.unstable_count;
  j["negative_stiffness"] = r.prediction.negative_stiffness;
  j["flutter_frequency_rad_s"] = round_significant(r.prediction.frequency);
  j["slowest_frequency_rad_s"] = number_or_null(r.prediction.slowest_frequency);
  j["growth_rate_predicted"] = number_or_null(r.growth_rate_predicted);
  j["growth_rate_measured"] = number_or_null(r.growth_rate_measured);
  j["growth_fit_window"] = {round_significant(r.fit_lower), round_significant(r.fit_upper)};
  j["energy_drift"] = number_or_null(r.energy_drift);
  j["perturbation_energy_J"] = round_significant(r.perturbation_energy);
  add_stats(j, r.stats);
  return j;
}

std::string spatial_history_csv(const dynamics::SpatialSimulation& r) {
  std::ostringstream out;
  out << "t_s,x_free_m,y_free_m,z_free_m,radius_free_m,energy_J,distance\n";
  for (const auto& s : r.samples) {
    out << format_number(s.t) << ',' << format_number(s.x_free) << ',' << format_number(s.y_free) << ','
        << format_number(s.z_free) << ',' << format_number(std::hypot(s.y_free, s.z_free)) << ','
        << format_number(s.energy) << ',' << format_number(s.distance) << '\n';
  }
  return out.str();
}

SimulationFiles write_spatial_outputs(const std::filesystem::path& dir, const dynamics::SpatialSimulationOptions& options,
                                      const dynamics::SpatialSimulation& r, const SimulationReportSettings& settings) {
  const dynamics::ChainSimulationOptions& run = options.run;
  SimulationFiles files{spatial_summary(options, r), {}, {"summary.json", "timing.json", "trajectory.csv"}};
  const auto thinned = [&](const std::string& file, double wanted_interval, std::size_t limit) {
    Thinned t = thin(r, run.sample_interval, file, wanted_interval, limit);
    if (!t.note.empty()) files.notes.push_back(t.note);
    return t;
  };
  write_file_atomically(dir / "summary.json", dump(files.summary));
  write_file_atomically(dir / "timing.json", dump(timing_summary(run.duration, r.wall_seconds, r.setup_seconds)));
  const Thinned trajectory =
      thinned("trajectory.csv", run.sample_interval, dynamics::estimate_work(run).max_configurations);
  write_file_atomically(dir / "trajectory.csv", centerline_csv(r, trajectory.every));
  const std::string caption = space_title(options);
  const std::string history = spatial_history_csv(r);
  const Transient window = transient_of(r);
  const Thinned frames = thinned("frames.png", settings.frame_interval, kMaxOverlaid);
  files.add_figures(dir, {side_views_figure(centerline_csv(r, frames.every, window.begin, window.end), caption, window,
                                            run.cable.length),
                          top_view_figure(history, caption, r, window), space_history_figure(history, caption, r)});
  if (settings.gif) {
    const Thinned gif = thinned("animation.gif", kGifInterval, kMaxGifFrames);
    files.add_animation(dir,
                             space_animation_figure(centerline_csv(r, gif.every), gif.frames, gif.interval, caption,
                                                    1.05 * run.cable.length),
                             5);
  }
  return files;
}


std::string space_simulation_section(const std::filesystem::path& out, const shooting::ShootingOptions& shooting) {
  struct Run {
    const char* folder;
    const char* title;
    double omega;  // rad/s
    dynamics::SpatialStart start;
    double duration;  // s
  };
  const Run runs[] = {
      {"simulation3d_stable", "Form 2 at omega = 12 rad/s, undamped: gyroscopically stabilized", 12.0,
       dynamics::SpatialStart::Eigenvector, 20.0},
      {"simulation3d_flutter", "Form 2 at alpha = 20, undamped: inside the flutter window",
       std::sqrt(20.0 * chain::kPaperChain.gravity / chain::kPaperChain.length), dynamics::SpatialStart::OutOfPlane,
       36.0},
  };
  std::ostringstream md;
  md << "## Dynamics in space\n\nThe chain in space (Coriolis forces), undamped, 16 elements, displaced by 1e-4 l "
        "from the discrete equilibrium, integrated by the midpoint rule at 0.01 s.\n\n";
  for (const Run& run : runs) {
    dynamics::SpatialSimulationOptions o;
    o.run = dynamics::paper_case(2);
    o.run.cable = chain::kPaperChain.properties(run.omega);
    o.run.shooting = shooting;
    o.run.elements = 16;
    o.run.damping = 0.0;
    o.run.duration = run.duration;
    o.run.perturbation = 1e-4;
    o.start = run.start;
    o.scheme = dynamics::default_scheme(o.run, o.start);
    const std::filesystem::path dir = out / run.folder;
    ensure_writable_directory(dir);
    // The notes of thinned files are the figures' business here: the report links the summary.
    const dynamics::SpatialSimulation r = dynamics::simulate_in_space(o);
    const bool drawn = output::was_drawn(write_spatial_outputs(dir, o, r, {.gif = false}).written, "history");
    const auto rate = [](double v) { return std::isfinite(v) ? format_number(v, 4) + " 1/s" : std::string("none"); };
    md << "### " << run.title << "\n\n[summary.json](" << run.folder << "/summary.json): largest distance from the "
       << "equilibrium " << format_number(r.max_distance / *o.run.perturbation, 3) << " eps, growth rate predicted "
       << rate(r.growth_rate_predicted) << ", measured " << rate(r.growth_rate_measured) << ", energy drift " << format_number(r.energy_drift, 2) << " of |E|.\n\n"
       << output::markdown_figure("history", std::string(run.folder) + "/history", drawn) << "\n\n"
       << output::markdown_figure("from above", std::string(run.folder) + "/top_view", drawn) << "\n\n";
  }
  return md.str();
}

}  // namespace helicoseir::report
