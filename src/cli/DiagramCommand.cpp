// `helicoseir diagram`: the bifurcation diagram (vertical state, branch points, the branches of the
// requested modes, labelled points) as CSV tables and figures (report/DiagramReport.hpp).
#include <chrono>
#include <iostream>
#include <optional>

#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "common/Progress.hpp"
#include "report/DiagramReport.hpp"
#include "report/ModeRange.hpp"

namespace helicoseir::cli {

namespace {

struct DiagramOptions {
  continuation::DiagramSettings settings;  // --alpha-max, --at and --accuracy as given
  std::string modes = "1-5";               // "N" or "N-M"
  // SI forms of --alpha-max and --at in rad/s, converted with the scales of `input` (--length, --gravity).
  std::optional<double> omega_max;
  std::vector<double> at_omega;
  PhysicalInput input;
  bool log_alpha = false, onset = false, quiet = false;
  std::string out = ".";
};

// The settings asked for, validated, the modes born above alpha-max left out (`skipped` says which).
// validate() speaks of alpha; with rad/s input, the message also says how the alpha values were obtained.
struct ValidatedDiagram {
  continuation::DiagramSettings settings;
  std::string skipped;
};

ValidatedDiagram validated_settings(const DiagramOptions& o) {
  continuation::DiagramSettings s = o.settings;
  if (o.omega_max) s.alpha_max = o.input.alpha_from_si("--omega-max", *o.omega_max);
  for (const double omega : o.at_omega) s.labels.push_back(o.input.alpha_from_si("--at-omega", omega));
  try {
    const auto [first, last] = parse_mode_range(o.modes);
    const report::ExistingModes modes = report::existing_modes(first, last, s.alpha_max);
    s.first_mode = modes.first;
    s.last_mode = modes.last;
    continuation::validate(s);
    return {s, modes.skipped_note(s.alpha_max)};
  } catch (const InputError& e) {
    if (!o.omega_max && o.at_omega.empty()) throw;
    throw InputError(std::string(e.what()) + " (alpha = omega^2 l / g from the rad/s input, l = " +
                     format_number(o.input.scales.length) + " m, g = " + format_number(o.input.scales.gravity) +
                     " m/s^2)");
  }
}

int run_diagram(const DiagramOptions& o) {
  const auto [settings, skipped] = validated_settings(o);
  if (!skipped.empty()) std::cerr << "helicoseir: note: " << skipped << '\n';
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const auto start = std::chrono::steady_clock::now();
  const continuation::BifurcationDiagram d =
      continuation::compute_diagram(settings, [&](const std::string& message) { progress.update(message); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.update("writing figures");
  const report::DiagramFiles files{!settings.labels.empty(), o.log_alpha, o.onset};  // shapes with --at or --at-omega
  const std::vector<std::string> written = report::write_diagram(o.out, d, files);
  outputs.commit();
  progress.finish();
  std::cout << report::diagram_summary(d, seconds, o.out, written);
  return 0;
}

}  // namespace

void register_diagram(CLI::App& app, Action& action) {
  auto options = std::make_shared<DiagramOptions>();
  auto* cmd = app.add_subcommand("diagram",
                                 "Bifurcation diagram: vertical state, branch points, branches of the given modes "
                                 "traced by pseudo-arclength continuation, labelled points; CSV tables and figures");
  cmd->add_option("--modes", options->modes,
                  "modes to trace, N or N-M (default 1-5); a mode born above --alpha-max is skipped with a note "
                  "(exit 2 when every one is)")
      ->check(mode_range(1, kMaxMode));
  auto* alpha_max = cmd->add_option("--alpha-max", options->settings.alpha_max,
                                    "end of every branch, dimensionless alpha = omega^2 l / g; above alpha_N of "
                                    "the first mode N, at most 1e4 (default 200)")
                        ->transform(number_in(0.0, kMaxAlpha, "alpha_N of the first mode < alpha-max <= 1e4"));
  auto* omega_max = cmd->add_option("--omega-max", options->omega_max,
                                    "end of every branch as omega in rad/s (> 0), with --length, --gravity")
                        ->transform(kPositive);
  add_accuracy_option(cmd, options->settings.shooting.accuracy, "a label's y_free");
  auto* at = cmd->add_option("--at", options->settings.labels,
                             "labelled points (UZ): comma-separated alpha values, each in (alpha_N, alpha-max] where N "
                             "is the first mode of --modes (default: none)")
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
  cmd->add_flag("--onset", options->onset, "draw the normal-form onset law beside each branch (onset_law.csv)");
  cmd->add_option("--out", options->out, "output folder, created if needed (default: the current folder)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_diagram(*options); }; });
}

}  // namespace helicoseir::cli
