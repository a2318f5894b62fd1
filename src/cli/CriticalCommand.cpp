#include <iostream>
#include <optional>
#include <string>

#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Serialize.hpp"
#include "cli/Validators.hpp"
#include "common/Format.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/NormalForm.hpp"

namespace helicoseir::cli {

namespace {
struct CriticalOptions {
  int modes = 5;
  bool json = false;
  PhysicalInput input;
};

// The pitchfork coefficients of the modes the tool traces (alpha_n <= kMaxAlpha); beyond, null.
std::optional<shooting::PitchforkCoefficients> pitchfork(const linear::CriticalValue& c) {
  if (c.alpha > kMaxAlpha) return std::nullopt;
  return shooting::pitchfork_coefficients(c.mode);
}

nlohmann::ordered_json rounded_or_null(const std::optional<shooting::PitchforkCoefficients>& p,
                                       double shooting::PitchforkCoefficients::*field) {
  return p ? nlohmann::ordered_json(round_significant((*p).*field)) : nlohmann::ordered_json();
}

std::string number_or_empty(const std::optional<shooting::PitchforkCoefficients>& p,
                            double shooting::PitchforkCoefficients::*field) {
  return p ? format_number((*p).*field) : std::string();
}

int run_critical(const CriticalOptions& o) {
  const auto table = linear::critical_table(o.modes, o.input.scales);
  using P = shooting::PitchforkCoefficients;
  if (o.json) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& c : table) {
      const auto p = pitchfork(c);
      rows.push_back({{"mode", c.mode}, {"j0", round_significant(c.j0)}, {"alpha", round_significant(c.alpha)},
                      {"omega", round_significant(c.omega)}, {"a2", rounded_or_null(p, &P::a2)},
                      {"onset_coefficient", rounded_or_null(p, &P::onset_coefficient)},
                      {"onset_correction", rounded_or_null(p, &P::onset_correction)}});
    }
    std::cout << dump(rows);
    return 0;
  }
  std::cout << "mode,j0,alpha,omega_rad_s,a2,onset_coefficient,onset_correction\n";
  for (const auto& c : table) {
    const auto p = pitchfork(c);
    std::cout << c.mode << ',' << format_number(c.j0) << ',' << format_number(c.alpha) << ','
              << format_number(c.omega) << ',' << number_or_empty(p, &P::a2) << ','
              << number_or_empty(p, &P::onset_coefficient) << ',' << number_or_empty(p, &P::onset_correction) << '\n';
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
  cmd->add_flag("--json", options->json,
                "print a JSON array of {mode, j0, alpha, omega, a2, onset_coefficient, onset_correction}: the pitchfork "
                "alpha = alpha_n + a2 tau_free^2, y_free = c_n sqrt(alpha - alpha_n) (1 + d_n (alpha - alpha_n)) "
                "(null for alpha_n > 1e4)");
  cmd->callback([options, &action] { action = [options] { return run_critical(*options); }; });
}

}  // namespace helicoseir::cli
