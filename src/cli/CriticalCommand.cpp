#include <iostream>

#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Serialize.hpp"
#include "cli/Validators.hpp"
#include "common/Format.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir::cli {

namespace {
struct CriticalOptions {
  int modes = 5;
  bool json = false;
  PhysicalInput input;
};

int run_critical(const CriticalOptions& o) {
  const auto table = linear::critical_table(o.modes, o.input.scales);
  if (o.json) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& c : table) {
      rows.push_back({{"mode", c.mode}, {"j0", round_significant(c.j0)}, {"alpha", round_significant(c.alpha)},
                      {"omega", round_significant(c.omega)}});
    }
    std::cout << dump(rows);
    return 0;
  }
  std::cout << "mode,j0,alpha,omega_rad_s\n";
  for (const auto& c : table) {
    std::cout << c.mode << ',' << format_number(c.j0) << ',' << format_number(c.alpha) << ','
              << format_number(c.omega) << '\n';
  }
  return 0;
}
}  // namespace

void register_critical(CLI::App& app, Action& action) {
  auto options = std::make_shared<CriticalOptions>();
  auto* cmd = app.add_subcommand("critical",
                                 "Critical values alpha_n = j0n^2/4 where mode n leaves the vertical state, and the "
                                 "hanging chain's angular frequencies omega_n = (j0n/2) sqrt(g/l) in rad/s");
  cmd->add_option("--modes", options->modes, "number of modes, 1 to 100000")->transform(integer_in(1, 100000));
  options->input.add_scale_options(cmd);
  cmd->add_flag("--json", options->json, "print a JSON array of {mode, j0, alpha, omega}");
  cmd->callback([options, &action] { action = [options] { return run_critical(*options); }; });
}

}  // namespace helicoseir::cli
