#include "cli/DiagramCommand.hpp"

#include <chrono>
#include <iostream>

#include "cli/Commands.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "common/Progress.hpp"
#include "report/DiagramReport.hpp"

namespace helicoseir::cli {

namespace {

continuation::DiagramSettings settings_of(const DiagramOptions& o) {
  const auto [first, last] = parse_mode_range(o.modes);
  continuation::DiagramSettings settings;
  settings.first_mode = first;
  settings.last_mode = last;
  settings.alpha_max = o.omega_max ? o.input.alpha_from_si("--omega-max", *o.omega_max) : o.alpha_max;
  settings.labels = o.at;
  settings.shooting.accuracy = o.accuracy;
  for (const double omega : o.at_omega) settings.labels.push_back(o.input.alpha_from_si("--at-omega", omega));
  return settings;
}

// validate() speaks of alpha; with rad/s input, also say how the alpha values were obtained.
void validate_settings(const continuation::DiagramSettings& settings, const DiagramOptions& o) {
  try {
    continuation::validate(settings);
  } catch (const InputError& e) {
    if (!o.omega_max && o.at_omega.empty()) throw;
    throw InputError(std::string(e.what()) + " (alpha = omega^2 l / g from the rad/s input, l = " +
                     format_number(o.input.scales.length) + " m, g = " + format_number(o.input.scales.gravity) +
                     " m/s^2)");
  }
}

}  // namespace

int run_diagram(const DiagramOptions& o) {
  const continuation::DiagramSettings settings = settings_of(o);
  validate_settings(settings, o);
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const auto start = std::chrono::steady_clock::now();
  const continuation::BifurcationDiagram d =
      continuation::compute_diagram(settings, [&](const std::string& message) { progress.update(message); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.update("writing figures");
  const report::DiagramFiles files{!settings.labels.empty(), o.log_alpha};  // shapes with --at or --at-omega
  const bool drawn = report::write_diagram(o.out, d, files);
  outputs.commit();
  progress.finish();
  std::cout << report::diagram_summary(d, seconds, o.out, files, drawn);
  return 0;
}

void register_diagram(CLI::App& app, Action& action) {
  auto options = std::make_shared<DiagramOptions>();
  auto* cmd = app.add_subcommand("diagram",
                                 "Bifurcation diagram: vertical state, branch points, branches of the given modes "
                                 "traced by pseudo-arclength continuation, labelled points; CSV tables and figures");
  cmd->add_option("--modes", options->modes, "modes to trace, N or N-M (default 1-5)")->check(mode_range(1, kMaxMode));
  auto* alpha_max = cmd->add_option("--alpha-max", options->alpha_max,
                                    "end of every branch, dimensionless alpha = omega^2 l / g; above alpha_M of "
                                    "the last mode, at most 1e4 (default 200)")
                        ->transform(number_in(0.0, kMaxAlpha, "alpha_M of the last mode < alpha-max <= 1e4"));
  auto* omega_max = cmd->add_option("--omega-max", options->omega_max,
                                    "end of every branch as omega in rad/s (> 0), with --length, --gravity")
                        ->transform(kPositive);
  cmd->add_option("--accuracy", options->accuracy,
                  "relative accuracy a label's y_free must reach, else exit 3; it matters only within about 1e-5 "
                  "(relative) above alpha_n, where y_free inherits the rounding of alpha (default 1e-10)")
      ->transform(number_in(0.0, 1.0, "0 < accuracy <= 1"));
  auto* at = cmd->add_option("--at", options->at,
                             "labelled points (UZ): comma-separated alpha values, each in (alpha_N, alpha-max]")
                 ->delimiter(',')
                 ->transform(kPositive);
  auto* at_omega = cmd->add_option("--at-omega", options->at_omega,
                                   "labelled points (UZ) as comma-separated omega values in rad/s (> 0)")
                       ->delimiter(',')
                       ->transform(kPositive);
  alpha_max->excludes(omega_max);
  at->excludes(at_omega);
  options->input.add_scale_options(cmd);
  cmd->add_flag("--log-alpha", options->log_alpha, "logarithmic alpha axis in diagram.png/.svg");
  cmd->add_option("--out", options->out, "output folder, created if needed (default .)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_diagram(*options); }; });
}

}  // namespace helicoseir::cli
