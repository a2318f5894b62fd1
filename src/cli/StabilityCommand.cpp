// `helicoseir stability`: the modal stability of one equilibrium (ANCF statics + lowest eigenvalues), or a
// sweep over the branches of a mode range with stability.csv, the diagram with stable parts solid and
// unstable parts dashed, the eigenvalues against alpha, the unstable eigenvectors of the paper's cases inside
// the sweep and report.md (built in report/StabilityReport). With --3d, the verdict in space of one equilibrium: the
// gyroscopic spectrum with the Coriolis force (report/GyroscopicReport).
#include <iostream>
#include <optional>
#include <string>

#include "ancf/StabilitySweep.hpp"
#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "common/OptionText.hpp"
#include "common/Progress.hpp"
#include "gyroscopic/GyroscopicSweep.hpp"
#include "lumped/ModelKind.hpp"
#include "report/GyroscopicReport.hpp"
#include "report/GyroscopicSweepReport.hpp"
#include "report/Json.hpp"
#include "report/ModeRange.hpp"
#include "report/StabilityReport.hpp"

namespace helicoseir::cli {

namespace {

struct StabilityOptions {
  PhysicalInput input;               // single point: --alpha or --omega
  std::optional<int> mode;           // single point: 0 = the vertical state
  std::string modes;                 // sweep: "N" or "N-M" (the vertical state is always included)
  double alpha_max = 50.0;
  std::optional<double> omega_max;   // sweep: alpha_max in rad/s, with the scales of `input`
  int points = 50;
  std::optional<int> elements;       // default: report::default_elements(the largest alpha asked for)
  StiffnessInput stiffness;          // --ea, --ei, --density (default EA/(mu g l) = 1e6, EI = 0)
  std::optional<int> eigenvalues;    // listed: default 6 in the plane, 12 in space
  bool three_d = false;              // the chain in space: the gyroscopic spectrum of the planar equilibrium
  std::string model = "ancf";        // --3d: the discretization, ancf or lumped (--elements: its beads)
  double damping = 0.0;              // --3d: gamma of D = gamma M, in sqrt(g/l), or 1/s with --omega
  std::string eigenvectors;          // one point: the listed eigenvectors' shapes as CSV into this file
  int threads = 0;                   // --3d sweep: branches computed at once (0: every core)
  double accuracy = ancf::seed_shooting_options().accuracy;  // of the shooting seed's y_free
  bool pointwise_strain = false;     // the locking-prone plain Green strain, for comparison
  bool json = false;
  std::string out = ".";
  bool quiet = false;
};

// Every option of `one` excludes every option of `other` (CLI11 reports "--a excludes --b").
void exclude_each_other(const std::vector<CLI::Option*>& one, const std::vector<CLI::Option*>& other) {
  for (CLI::Option* a : one) {
    for (CLI::Option* b : other) a->excludes(b);
  }
}

lumped::ModelKind model_kind(const StabilityOptions& o) { return lumped::parse_model_kind(o.model); }

// The default --elements: the planar rule (report::default_elements), or the lumped chain's beads.
int default_mesh(const StabilityOptions& o, double largest_alpha) {
  return model_kind(o) == lumped::ModelKind::Lumped ? report::kDefaultBeads : report::default_elements(largest_alpha);
}

ancf::AnalysisOptions analysis_options(const StabilityOptions& o) {
  ancf::AnalysisOptions a;
  const double largest_alpha = o.mode      ? o.input.resolved_alpha()
                               : o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max)
                                             : o.alpha_max;
  a.elements = o.elements ? *o.elements : default_mesh(o, largest_alpha);
  // A single point on the default mesh may be solved again on the mesh that follows its shape; a mesh the
  // user gave is kept (the failure names the one to give), and a sweep's points share one mesh.
  a.refine_mesh_for_shape = o.mode.has_value() && !o.elements;
  a.axial_stiffness = o.stiffness.axial_ratio(o.input.scales, a.axial_stiffness);  // default: the analysis's 1e6
  a.bending_stiffness = o.stiffness.bending_ratio(o.input.scales);
  a.stability.eigenvalues = o.eigenvalues.value_or(6);
  a.shooting.accuracy = o.accuracy;
  if (o.pointwise_strain) a.discretization.strain_degree = ancf::Discretization::kPointwiseStrain;
  a.validate();
  report::require_model_options(model_kind(o), a);
  return a;
}

// Locking of the default element (or spurious tension on too few beads) is a numerical failure; with
// --pointwise-strain it is what was asked for.
void refuse_locking(const StabilityOptions& o, const ancf::EquilibriumStability& r) {
  if (o.pointwise_strain || !r.locking_suspected) return;
  throw ConvergenceError("the equilibrium at alpha = " + format_number(r.alpha, 6) + ", mode " +
                         std::to_string(r.mode) + " on " + report::mesh_text(model_kind(o), r.elements) +
                         " is not trustworthy: " + r.warnings.front());
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "helicoseir: warning: " << w << '\n';
}

// SI input (a rate in rad/s): every rate is then in 1/s, the damping too.
bool si_input(const StabilityOptions& o) { return o.input.si_given() || o.omega_max.has_value(); }

gyroscopic::GyroscopicOptions spectrum_options(const StabilityOptions& o) {
  gyroscopic::GyroscopicOptions g;
  g.damping = si_input(o) ? o.damping * o.input.scales.time_scale() : o.damping;
  g.eigenvalues = o.eigenvalues.value_or(g.eigenvalues);
  g.validate();
  return g;
}

int run_point_in_space(const StabilityOptions& o) {
  report::GyroscopicReportSettings settings{.scales = o.input.scales, .si = si_input(o), .analysis = analysis_options(o),
                                            .model = model_kind(o), .gyroscopic = spectrum_options(o)};
  settings.gyroscopic.eigenvectors = !o.eigenvectors.empty();
  if (!o.eigenvectors.empty()) ensure_writable_file(o.eigenvectors);
  const gyroscopic::GyroscopicState p = report::analyze_gyroscopic_point(o.input.resolved_alpha(), *o.mode, settings);
  refuse_locking(o, p.planar);
  print_warnings(report::gyroscopic_warnings(p, settings));
  if (!o.eigenvectors.empty()) write_file_atomically(o.eigenvectors, report::eigenvector_csv(p, settings));
  std::cout << (o.json ? report::dump(report::gyroscopic_json(p, settings)) : report::gyroscopic_table(p, settings));
  return 0;
}

int run_point(const StabilityOptions& o) {
  if (o.three_d) return run_point_in_space(o);
  report::StabilityReportSettings settings{.scales = o.input.scales, .analysis = analysis_options(o), .si = si_input(o)};
  if (!o.eigenvectors.empty()) ensure_writable_file(o.eigenvectors);
  const ancf::EquilibriumStability r = ancf::analyze_mode(o.input.resolved_alpha(), *o.mode, settings.analysis);
  refuse_locking(o, r);
  print_warnings(r.warnings);
  if (!o.eigenvectors.empty()) {
    write_file_atomically(o.eigenvectors, report::planar_eigenvector_csv(r, settings.analysis));
  }
  const nlohmann::ordered_json j = report::point_json(r, settings);
  std::cout << (o.json ? report::dump(j) : report::text_table(j));
  return 0;
}

double sweep_alpha_max(const StabilityOptions& o) {
  return o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max) : o.alpha_max;
}

// The vertical state and the modes of --modes; a mode born above alpha-max stays in (report.md says so)
// and is noted on stderr; exit 2 when none of them exists.
std::vector<int> sweep_modes(const StabilityOptions& o) {
  const auto [first, last] = parse_mode_range(o.modes);
  const report::ExistingModes existing = report::existing_modes(first, last, sweep_alpha_max(o));
  const std::string skipped = existing.skipped_note(sweep_alpha_max(o));
  if (!skipped.empty()) std::cerr << "helicoseir: note: " << skipped << '\n';
  std::vector<int> modes{0};
  for (int m = existing.first; m <= existing.requested_last; ++m) modes.push_back(m);
  return modes;
}

int run_sweep_in_space(const StabilityOptions& o) {
  gyroscopic::GyroscopicSweepOptions sweep;
  sweep.modes = sweep_modes(o);
  sweep.alpha_max = sweep_alpha_max(o);
  sweep.threads = o.threads;
  sweep.model = model_kind(o);
  sweep.analysis = analysis_options(o);
  sweep.spectrum = spectrum_options(o);
  sweep.validate();
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  progress.update("sweeping " + std::to_string(sweep.modes.size()) + " branches in space");
  const gyroscopic::GyroscopicSweep result = gyroscopic::gyroscopic_sweep(sweep);
  progress.update("writing figures");
  const std::vector<std::string> written = report::write_spatial_outputs(o.out, result, sweep);
  outputs.commit();  // before the exit 3 for failed states: the sweep writes everything
  progress.finish();
  std::cout << report::spatial_summary(result, o.out, written);
  const std::string failed = report::spatial_failure_summary(result, o.out);
  if (!failed.empty()) throw ConvergenceError(failed);
  return 0;
}

int run_sweep(const StabilityOptions& o) {
  if (o.three_d) return run_sweep_in_space(o);
  ancf::SweepOptions sweep;
  sweep.modes = sweep_modes(o);
  sweep.alpha_max = sweep_alpha_max(o);
  sweep.points = o.points;
  const report::StabilityReportSettings settings{.scales = o.input.scales, .analysis = analysis_options(o)};
  sweep.analysis = settings.analysis;
  sweep.validate();
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const auto branches = ancf::sweep_stability(sweep, [&](const std::string& m) { progress.update(m); });
  progress.finish();
  const std::vector<std::string> written = report::write_stability_outputs(o.out, branches, sweep, settings);
  outputs.commit();  // before the exit 3 for failed points: the sweep writes everything
  std::cout << report::stability_summary(branches, o.out, written);
  const std::string failed = report::failure_summary(branches, o.out);
  if (!failed.empty()) throw ConvergenceError(failed);
  return 0;
}

int run_stability(const StabilityOptions& o) {
  if (o.mode.has_value() == !o.modes.empty()) {
    throw InputError("give either --mode N (one equilibrium, with --alpha or --omega) or --modes N-M (a sweep "
                     "to --alpha-max)");
  }
  return o.mode ? run_point(o) : run_sweep(o);
}

}  // namespace

void register_stability(CLI::App& app, Action& action) {
  auto o = std::make_shared<StabilityOptions>();
  auto* cmd = app.add_subcommand(
      "stability",
      "Modal stability of planar equilibria from the ANCF cable: statics by Newton, lowest eigenvalues of "
      "K v = lambda M v (one point with --mode, or a sweep over --modes to --alpha-max); with --3d the verdict in "
      "space: the gyroscopic spectrum (lambda^2 M + lambda G + K) x = 0 with the Coriolis force");
  o->input.add_options(cmd);
  auto* mode = cmd->add_option("--mode", o->mode, "one equilibrium: mode n >= 1, or 0 for the vertical state")
                   ->transform(integer_in(0, kMaxMode));
  auto* modes =
      cmd->add_option("--modes", o->modes,
                      "sweep: modes 'N' or 'N-M' (the vertical state is always included); a mode born above "
                      "--alpha-max is skipped with a note (exit 2 when every one is); the paper's cases (mode 2 at "
                      "alpha = 14.6789, mode 3 at 40.7747) are analysed when inside --modes and --alpha-max")
          ->check(mode_range(1, kMaxMode));
  auto* alpha_max =
      cmd->add_option("--alpha-max", o->alpha_max, "sweep: largest alpha, 0 < alpha-max <= 1e4 (default 50)")
          ->transform(number_in(0.0, kMaxAlpha, "0 < alpha-max <= 1e4"));
  auto* omega_max = cmd->add_option("--omega-max", o->omega_max,
                                    "sweep: largest omega in rad/s (> 0), with --length, --gravity")
                        ->transform(kPositive);
  alpha_max->excludes(omega_max);
  auto* points = cmd->add_option("--points", o->points, "sweep: points per branch, 1 to 10000 (default 50)")
                     ->transform(integer_in(1, 10000));
  cmd->add_option("--elements", o->elements, "ANCF elements, 1 to " + std::to_string(kMaxElements) +
                                                  " (default 64; 256 above alpha = 100, where high modes turn sharply; one point that does not converge on the "
                                                  "default is solved again on a mesh with at most " + format_number(ancf::kMaxTurnPerElement, 2) +
                                                  " rad of turn per element); "
                                                  "with --model lumped the beads (default " +
                                                  std::to_string(report::kDefaultBeads) + ")")
      ->transform(integer_in(1, kMaxElements));
  add_stiffness_options(cmd, o->stiffness, {.ea = "EA/(mu g l) = 1e6, nearly inextensible",
                                            .density = "none, --ea and --ei dimensionless", .bending = true});
  cmd->add_option("--accuracy", o->accuracy,
                  "relative accuracy of the shooting seed's y_free, else exit 3 (default 1e-8); it matters only "
                  "within about 1e-7 (relative) above alpha_n, where y_free inherits the rounding of alpha")
      ->transform(number_in(0.0, 1.0, "0 < accuracy <= 1"));
  cmd->add_option("--eigenvalues", o->eigenvalues,
                  "lowest eigenvalues reported, 1 to 50 (default 6; with --3d 12, and every unstable one)")
      ->transform(integer_in(1, 50));
  auto* three_d = cmd->add_flag("--3d", o->three_d,
                                "one equilibrium in space: its gyroscopic spectrum with the Coriolis force, Krein "
                                "signatures, negative stiffness in and out of plane, verdict stable, flutter or "
                                "divergence");
  cmd->add_option("--damping", o->damping,
                  "--3d: damping gamma of D = gamma M relative to the rotating frame, 0 to 1000, in sqrt(g/l) "
                  "(in 1/s with --omega or --omega-max); default 0")
      ->transform(number_from_to(0.0, kMaxDamping, kDampingRangeText))
      ->needs(three_d);
  cmd->add_option("--model", o->model,
                  "--3d: the discretization, ancf (the ANCF cable, default) or lumped (a bead-spring chain, an "
                  "independent cross-check; --elements counts its beads, default " +
                      std::to_string(report::kDefaultBeads) + ", converged to 1e-2 in the window edges)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              lumped::parse_model_kind(text);
              return {};
            } catch (const InputError& e) {
              return e.what();
            }
          },
          "ancf|lumped"))
      ->needs(three_d);
  points->excludes(three_d);  // the sweep in space samples by its own step and refines
  auto* threads = cmd->add_option("--threads", o->threads,
                                  "--3d sweep: branches computed at once, 1 to 256 (default: every core); the "
                                  "files are the same for any count")
                      ->transform(integer_in(1, 256))
                      ->needs(three_d);
  auto* eigenvectors = cmd->add_option("--eigenvectors", o->eigenvectors,
                  "one point: write the listed eigenvectors as CSV, one row per node: in the plane "
                  "k,lambda,s,x,y,dx,dy,dx_unit,dy_unit (mass-normalized, and scaled to a largest nodal displacement "
                  "of 1); with --3d k,re_lambda,im_lambda,s,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im (mass-normalized); "
                  "see docs/formats.md");
  cmd->add_flag("--pointwise-strain", o->pointwise_strain,
                "use the plain Green strain with exact integration (locks at high EA; for comparison)");
  auto* json =
      cmd->add_flag("--json", o->json,
                    "one point: print one JSON object (eigenvalues in g/l, with --3d in sqrt(g/l); SI under \"si\")");
  auto* out = cmd->add_option("--out", o->out, "sweep: output folder, created if needed (default: the current folder)");
  // An option of the other form would be silently ignored: refuse it instead.
  exclude_each_other({mode, cmd->get_option("--alpha"), cmd->get_option("--omega"), json, eigenvectors},
                     {modes, alpha_max, omega_max, points, out, threads});
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
  cmd->callback([o, &action] { action = [o] { return run_stability(*o); }; });
}

}  // namespace helicoseir::cli
