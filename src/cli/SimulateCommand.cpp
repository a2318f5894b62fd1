// `helicoseir simulate`: the rotating-frame dynamics of the ANCF chain started at an equilibrium form, in the
// plane (paper section 4, Figs. 4 and 5) or in space (--3d); its files are built in report/SimulationReport.
#include <iostream>
#include <optional>
#include <string>

#include "chain/PaperCases.hpp"
#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "output/Figure.hpp"
#include "report/Json.hpp"
#include "report/RunLimits.hpp"
#include "report/SimulationReport.hpp"

namespace helicoseir::cli {

namespace {

// The defaults are the paper's chain.
struct SimulateOptions {
  PhysicalInput input;          // --alpha or --omega (rad/s), --length (m), --gravity (m/s^2)
  int mode = 2;                 // start form
  double time = 3.0;            // s
  double damping = chain::kPaperChain.damping;  // gamma, 1/s
  int elements = 32;
  std::optional<double> perturb;  // fraction of l along the most unstable eigenvector; none: the paper's start
  StiffnessInput stiffness;     // --ea, --density; default: the paper's chain
  double frame_interval = 0.05; // s between the overlaid positions of frames.png
  bool gif = true;              // animation.gif
  bool space = false;           // --3d: CableModel<3> with the Coriolis forces
  bool out_of_plane = false;    // --out-of-plane: displace along the lowest out-of-plane stiffness mode
  int eigenvector = 0;          // --eigenvector K (0: not given; the default start in space is K = 1)
  std::string out = "simulation";
  bool quiet = false;
};
namespace fs = std::filesystem;
constexpr double kSampleInterval = 0.01;   // s between history samples
dynamics::ChainSimulationOptions run_options(const SimulateOptions& o) {
  const double alpha = o.input.resolved_alpha();
  dynamics::ChainSimulationOptions r;
  r.cable.length = o.input.scales.length;
  // Only EA / (mu g l) enters the motion; mu sets the unit of the energy (J).
  r.cable.density = o.stiffness.density.value_or(chain::kPaperChain.density);
  r.cable.axial_stiffness =
      o.stiffness.axial_newtons(r.cable.density, o.input.scales, chain::kPaperChain.axial_stiffness);
  r.cable.bending_stiffness = 0.0;
  r.cable.gravity = o.input.scales.gravity;
  r.cable.omega = o.input.scales.omega_from_alpha(alpha);
  report::check_stiffness(r.cable);
  r.cable.validate();
  r.elements = o.elements;
  r.mode = o.mode;
  r.damping = o.damping;
  r.duration = o.time;
  r.perturbation = o.perturb;
  r.sample_interval = kSampleInterval;
  report::check_work(r);
  dynamics::validate(r);
  return r;
}

dynamics::SpatialSimulationOptions space_options(const SimulateOptions& o) {
  const std::string direction = o.out_of_plane ? "--out-of-plane" : "--eigenvector";
  if ((o.out_of_plane || o.eigenvector > 0) && o.perturb.value_or(0.0) == 0.0) {
    throw InputError(direction + " needs --perturb EPS with EPS != 0; valid: -0.5 to 0.5 (a fraction of l)");
  }
  if (o.out_of_plane && o.eigenvector > 0) {
    throw InputError("--out-of-plane and --eigenvector " + std::to_string(o.eigenvector) + " are two directions: give one");
  }
  dynamics::SpatialSimulationOptions r;
  r.run = run_options(o);
  r.start = !o.perturb        ? dynamics::SpatialStart::Rest
            : o.out_of_plane ? dynamics::SpatialStart::OutOfPlane
                             : dynamics::SpatialStart::Eigenvector;
  r.eigenvector = std::max(1, o.eigenvector);
  r.scheme = dynamics::default_scheme(r.run, r.start);
  return r;
}

int run_simulate(const SimulateOptions& o) {
  if ((o.out_of_plane || o.eigenvector > 0) && !o.space) {
    throw InputError(std::string(o.out_of_plane ? "--out-of-plane" : "--eigenvector") +
                     " is a direction in space: add --3d");
  }
  const dynamics::ChainSimulationOptions run = run_options(o);
  const dynamics::SpatialSimulationOptions space = o.space ? space_options(o) : dynamics::SpatialSimulationOptions{};
  const fs::path dir(o.out);
  ensure_writable_directory(dir);
  OutputRun outputs(dir);
  const Progress progress(o.quiet);
  const std::string cap = std::to_string(dynamics::estimate_work(run).step_cap);
  const auto report_progress = [&](double t, long steps) {
    progress.update("simulate: t = " + format_number(t, 3) + " of " + format_number(o.time, 3) + " s, " +
                    std::to_string(steps) + " steps (cap " + cap + ")");
  };
  const report::SimulationReportSettings settings{.frame_interval = o.frame_interval, .gif = o.gif};
  const auto simulate_and_write = [&]() -> report::SimulationFiles {
    if (o.space) {
      const dynamics::SpatialSimulation r = dynamics::simulate_in_space(space, report_progress);
      progress.finish();
      return report::write_spatial_outputs(dir, space, r, settings);
    }
    const dynamics::ChainSimulation r = dynamics::simulate_chain(run, report_progress);
    progress.finish();
    return report::write_simulation_outputs(dir, run, r, settings);
  };
  const report::SimulationFiles files = simulate_and_write();
  for (const std::string& note : files.notes) std::cerr << "helicoseir: note: " << note << '\n';
  outputs.commit();
  // stdout is the summary's JSON: the files written are said on stderr, as the notes.
  std::cerr << "simulate: " << output::wrote_line(o.out, files.written) << '\n';
  std::cout << report::dump(files.summary);
  return 0;
}

}  // namespace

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
                  "(max |y| = 1), -0.5 to 0.5; 0: exactly the discrete equilibrium; not given (default): the "
                  "paper's start, the shooting shape")
      ->transform(number_from_to(-0.5, 0.5, "-0.5 to 0.5 (a fraction of l)"));
  add_stiffness_options(cmd, o->stiffness,
                        {.ea = "the paper's steel chain, EA = 1e5 N (E = 1e10 Pa, A = 1e-5 m^2), EA/(mu g l) = "
                               "1.3e5 at l = 1 m; EA/(mu g l) must lie in " + std::string(report::kStiffnessRatioRange),
                         .density = "the paper's 0.0785 kg/m (steel, A = 1e-5 m^2), --ea dimensionless; only "
                                    "EA/(mu g l) enters the motion, mu sets the unit of the energy",
                         .bending = false});
  cmd->add_option("--frame-interval", o->frame_interval,
                  "s between the overlaid positions in frames.png, 0.01 to 1000 (default 0.05; at most 201 "
                  "positions, a longer run shows them farther apart)")
      ->transform(number_from_to(0.01, 1000.0, "0.01 to 1000 s"));
  cmd->add_flag("--3d", o->space,
                "the chain in space: Coriolis forces, centrifugal load normal to the axis, the gyroscopic "
                "spectrum's prediction; a start displaced from the discrete equilibrium (--perturb) with a damping below "
                "sqrt(g/l) (3.1 1/s for l = 1 m) by the midpoint rule at a fixed step (no numerical dissipation), "
                "every other run by generalized-alpha; adds top_view.png");
  cmd->add_flag("--out-of-plane", o->out_of_plane,
                "with --3d and --perturb EPS: displace along the lowest out-of-plane stiffness mode instead of an "
                "eigenvector");
  cmd->add_option("--eigenvector", o->eigenvector,
                  "with --3d and --perturb EPS: start at the discrete equilibrium displaced by EPS * l (mass-weighted "
                  "RMS) along the real part of the K-th eigenvector of the gyroscopic spectrum (smallest |lambda| "
                  "first), 1 to " + std::to_string(dynamics::kListedEigenvalues) + " (default 1)")
      ->transform(integer_in(1, dynamics::kListedEigenvalues));
  cmd->add_flag("!--no-gif", o->gif, "skip animation.gif");
  cmd->add_option("--out", o->out, "output folder (created if needed; default ./simulation)");
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
  cmd->callback([o, &action] { action = [o] { return run_simulate(*o); }; });
}

}  // namespace helicoseir::cli
