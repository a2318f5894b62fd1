#include "cli/SimulateCommand.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli/Commands.hpp"
#include "cli/Serialize.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "output/Figure.hpp"

namespace helicoseir::cli {

namespace {
namespace fs = std::filesystem;
constexpr int kPointsPerElement = 4;       // centerline resolution in the CSV and figures
constexpr double kSampleInterval = 0.01;   // s between history samples
constexpr double kGifInterval = 0.02;      // s between animation frames
constexpr std::size_t kMaxOverlaid = 201;  // positions in frames.png (10 s at the default 0.05 s)
constexpr std::size_t kMaxGifFrames = 501; // frames of animation.gif (10 s at 0.02 s)
// EA / (mu g l): below 10 the chain stretches by more than a tenth; above 1e9 the static Newton solve
// stalls in round-off (1.3e10 failed) and the step shrinks (1.3e16 took 2 million steps per second).
constexpr double kMinStiffness = 10.0, kMaxStiffness = 1e9;
constexpr const char* kStiffnessRange = "10 to 1e9";

// A finite number in the closed interval [low, high]; Validators.hpp has the open and half-open kinds only.
CLI::Validator number_from_to(double low, double high, const std::string& range_text) {
  return detail::number_where([low, high](double v) { return v >= low && v <= high; }, range_text);
}

void check_stiffness(const SimulateOptions& o) {
  const double ratio = o.ea / (o.density * o.input.scales.gravity * o.input.scales.length);
  if (ratio >= kMinStiffness && ratio <= kMaxStiffness) return;
  throw InputError("--ea " + format_number(o.ea) + " N with --density " + format_number(o.density) + " kg/m, l = " +
                   format_number(o.input.scales.length) + " m and g = " + format_number(o.input.scales.gravity) +
                   " m/s^2 give EA / (mu g l) = " + format_number(ratio, 3) + "; valid: " + kStiffnessRange +
                   " (the paper's steel chain: 1.3e5)");
}

void check_work(const SimulateOptions& o, const dynamics::ChainSimulationOptions& r) {
  const dynamics::WorkEstimate work = dynamics::estimate_work(r);
  if (work.affordable) return;
  throw InputError("--time " + format_number(o.time) + " s with --elements " + std::to_string(o.elements) +
                   " needs at least " + std::to_string(work.minimal_steps) + " steps (one per " +
                   format_number(r.control.max_step) + " s at the largest) of " + std::to_string(o.elements) +
                   " elements; valid: steps x elements <= " + format_number(0.5 * r.limits.max_element_steps, 3) +
                   ": shorten --time or use fewer --elements");
}

dynamics::ChainSimulationOptions run_options(const SimulateOptions& o) {
  const double alpha = o.input.resolved_alpha();
  check_stiffness(o);
  dynamics::ChainSimulationOptions r;
  r.cable = {.length = o.input.scales.length, .density = o.density, .axial_stiffness = o.ea,
             .bending_stiffness = 0.0, .gravity = o.input.scales.gravity,
             .omega = o.input.scales.omega_from_alpha(alpha)};
  r.cable.validate();
  r.elements = o.elements;
  r.mode = o.mode;
  r.damping = o.damping;
  r.duration = o.time;
  r.perturbation = o.perturb;
  r.sample_interval = kSampleInterval;
  check_work(o, r);
  dynamics::validate(r);
  return r;
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(round_significant(v)) : nlohmann::ordered_json(nullptr);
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

// Centerline of every `every`-th kept configuration; two blank lines end each, so that gnuplot sees one
// data set per time (`index k`).
std::string centerline_csv(const dynamics::ChainSimulation& r, const ancf::CableModel<2>& model, std::size_t every) {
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

// A file that shows every `every`-th kept configuration: the stride and, when it is coarser than asked
// for, a note on stderr saying so (the limits keep files and memory bounded on long runs).
struct Thinned {
  std::size_t every = 1;
  std::size_t frames = 0;
  double interval = 0.0;  // s between the frames shown
};

Thinned thin(const dynamics::ChainSimulation& r, const std::string& file, double wanted_interval, std::size_t limit) {
  const double kept_interval = kSampleInterval * static_cast<double>(r.configuration_stride);
  const std::size_t kept = r.configurations.size();
  Thinned t;
  t.every = dynamics::thinning_stride(kept, wanted_interval / kept_interval, limit);
  t.frames = dynamics::thinned_count(kept, t.every);
  t.interval = kept_interval * static_cast<double>(t.every);
  const double asked = kSampleInterval * std::max(1.0, std::round(wanted_interval / kSampleInterval));
  if (t.frames > 1 && t.interval > asked * (1.0 + 1e-9)) {
    std::cerr << "helicoseir: note: " << file << " shows " << t.frames << " positions " << format_number(t.interval, 3)
              << " s apart, not " << format_number(asked, 3) << " s: the limit is " << limit << " positions\n";
  }
  return t;
}

std::string title(const SimulateOptions& o, const dynamics::ChainSimulationOptions& run) {
  std::ostringstream t;
  t << "form " << o.mode << " at omega = " << format_number(run.cable.omega, 4) << " rad/s (alpha = "
    << format_number(run.cable.alpha(), 4) << "), gamma = " << format_number(o.damping, 4) << " 1/s";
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

SimulateOptions paper_simulation(int mode, const std::string& out, double time) {
  const dynamics::ChainSimulationOptions paper = dynamics::paper_case(mode);
  SimulateOptions o;
  o.input.omega = paper.cable.omega;
  o.input.scales.length = paper.cable.length;
  o.input.scales.gravity = paper.cable.gravity;
  o.mode = mode;
  o.time = time;
  o.damping = paper.damping;
  o.density = paper.cable.density;
  o.ea = paper.cable.axial_stiffness;
  o.out = out;
  o.quiet = true;
  return o;
}

nlohmann::ordered_json simulation_summary(const SimulateOptions& o, const dynamics::ChainSimulationOptions& run,
                                          const dynamics::ChainSimulation& r) {
  const double relative = std::abs(std::abs(r.y_free_final) - r.y_free_mode1) / r.y_free_mode1;
  nlohmann::ordered_json j;
  j["alpha"] = round_significant(run.cable.alpha());
  j["omega_rad_s"] = round_significant(run.cable.omega);
  j["start_mode"] = o.mode;
  j["elements"] = o.elements;
  j["time_s"] = round_significant(o.time);
  j["damping_1_s"] = round_significant(o.damping);
  j["perturbation"] = round_significant(o.perturb);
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
  j["real_time_factor"] = round_significant(o.time / r.wall_seconds, 3);
  return j;
}

int run_simulate(const SimulateOptions& o) {
  const dynamics::ChainSimulationOptions run = run_options(o);
  const fs::path dir(o.out);
  ensure_writable_directory(dir);
  OutputRun outputs(dir);
  const Progress progress(o.quiet);
  const dynamics::WorkEstimate work = dynamics::estimate_work(run);
  const std::string cap = std::to_string(work.step_cap);
  const dynamics::ChainSimulation r = dynamics::simulate_chain(run, [&](double t, long steps) {
    progress.update("simulate: t = " + format_number(t, 3) + " of " + format_number(o.time, 3) + " s, " +
                    std::to_string(steps) + " steps (cap " + cap + ")");
  });
  progress.finish();
  const ancf::CableModel<2> model(run.cable, run.elements);

  const nlohmann::ordered_json summary = simulation_summary(o, run, r);
  write_file_atomically(dir / "summary.json", dump(summary));
  const Thinned trajectory = thin(r, "trajectory.csv", kSampleInterval, work.max_configurations);
  write_file_atomically(dir / "trajectory.csv", centerline_csv(r, model, trajectory.every));
  const std::string caption = title(o, run);
  const Thinned frames = thin(r, "frames.png", o.frame_interval, kMaxOverlaid);
  output::render(dir, {frames_figure(centerline_csv(r, model, frames.every), caption),
                       history_figure(history_csv(r), caption, r.y_free_mode1)});
  if (o.gif) {
    const Thinned gif = thin(r, "animation.gif", kGifInterval, kMaxGifFrames);
    output::render_animation(dir,
                             animation_figure(centerline_csv(r, model, gif.every), gif.frames, gif.interval, caption,
                                              1.05 * run.cable.length),
                             5);
  }
  outputs.commit();
  std::cout << dump(summary);
  return 0;
}

void register_simulate(CLI::App& app, Action& action) {
  auto o = std::make_shared<SimulateOptions>();
  const dynamics::WorkLimits limits;  // the defaults, stated from the values the run uses
  auto* cmd = app.add_subcommand(
      "simulate", "Damped rotating-frame dynamics of the ANCF chain from an equilibrium form (paper Figs. 4 and 5): "
                  "frames, history, trajectory CSV, summary.json. History every 0.01 s; trajectory.csv every 0.01 s "
                  "up to " + format_number(limits.max_configuration_nodes) + " nodes in all (1515 positions of 32 "
                  "elements), evenly thinned beyond; a run needing more than " +
                  format_number(0.5 * limits.max_element_steps, 3) + " steps x elements is refused, one taking more "
                  "than " + std::to_string(limits.base_steps) + " + " + format_number(limits.steps_per_time) +
                  " steps per simulated second (at most " + format_number(limits.max_element_steps, 3) +
                  " / elements) stops with exit 3");
  o->input.add_options(cmd);
  cmd->add_option("--mode", o->mode, "start form n, 1 to 1000 (default 2); needs alpha > alpha_n")
      ->transform(integer_in(1, 1000));
  cmd->add_option("--time", o->time, "simulated time T in s, 0.01 to 1000 (required)")
      ->transform(number_from_to(0.01, 1000.0, "0.01 to 1000 s"))
      ->required();
  cmd->add_option("--damping", o->damping, "Rayleigh damping gamma in 1/s, 0 to 1000 (default 10 as in the paper)")
      ->transform(number_from_to(0.0, 1000.0, "0 to 1000 1/s"));
  cmd->add_option("--elements", o->elements, "ANCF elements, 2 to 2000 (default 32)")->transform(integer_in(2, 2000));
  cmd->add_option("--perturb", o->perturb,
                  "start at the discrete equilibrium displaced by EPS * l along the most unstable eigenvector "
                  "(max |y| = 1), -0.5 to 0.5; 0 (default): the paper's start, the shooting shape")
      ->transform(number_from_to(-0.5, 0.5, "-0.5 to 0.5 (a fraction of l)"));
  cmd->add_option("--density", o->density,
                  "linear density mu in kg/m, 1e-6 to 1e6 (default 0.0785: steel, A = 1e-5 m^2); "
                  "EA / (mu g l) must lie in " + std::string(kStiffnessRange))
      ->transform(number_from_to(1e-6, 1e6, "1e-6 to 1e6 kg/m"));
  cmd->add_option("--ea", o->ea, "axial stiffness EA in N, 1e-3 to 1e12 (default 1e5: E = 1e10 Pa, A = 1e-5 m^2)")
      ->transform(number_from_to(1e-3, 1e12, "1e-3 to 1e12 N"));
  cmd->add_option("--frame-interval", o->frame_interval,
                  "s between the overlaid positions in frames.png, 0.01 to 1000 (default 0.05; at most 201 "
                  "positions, a longer run shows them farther apart)")
      ->transform(number_from_to(0.01, 1000.0, "0.01 to 1000 s"));
  cmd->add_flag("!--no-gif", o->gif, "skip animation.gif");
  cmd->add_option("--out", o->out, "output folder (created if needed; default ./simulation)");
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
  cmd->callback([o, &action] { action = [o] { return run_simulate(*o); }; });
}

}  // namespace helicoseir::cli
