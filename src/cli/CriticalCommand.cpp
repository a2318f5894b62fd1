#include <iostream>

#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Validators.hpp"
#include "common/Limits.hpp"
#include "linear/BesselLinearization.hpp"
#include "report/Json.hpp"

namespace helicoseir::cli {

namespace {
struct CriticalOptions {
  int modes = 5;
  bool json = false;
  PhysicalInput input;
};

int run_critical(const CriticalOptions& o) {
  const auto rows = report::critical_rows(linear::critical_table(o.modes, o.input.scales));
  std::cout << (o.json ? report::dump(report::to_json(rows)) : report::critical_csv(rows));
  return 0;
}
}  // namespace

void register_critical(CLI::App& app, Action& action) {
  auto options = std::make_shared<CriticalOptions>();
  auto* cmd = app.add_subcommand("critical",
                                 "Critical values alpha_n = j0n^2/4 where mode n leaves the vertical state, and the "
                                 "hanging chain's angular frequencies omega_n = (j0n/2) sqrt(g/l) in rad/s");
  cmd->add_option("--modes", options->modes, "number of modes, 1 to 100000 (default 5)")->transform(integer_in(1, kMaxSamples));
  options->input.add_scale_options(cmd);
  cmd->add_flag("--json", options->json,
                "print a JSON array of {mode, j0, alpha, omega, a2, onset_coefficient, onset_correction}: the pitchfork "
                "alpha = alpha_n + a2 tau_free^2, y_free = c_n sqrt(alpha - alpha_n) (1 + d_n (alpha - alpha_n)) "
                "(null for alpha_n > 1e4)");
  cmd->callback([options, &action] { action = [options] { return run_critical(*options); }; });
}

}  // namespace helicoseir::cli
