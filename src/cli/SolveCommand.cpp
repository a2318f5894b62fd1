#include <iostream>

#include "cli/Commands.hpp"
#include "cli/PhysicalInput.hpp"
#include "cli/Validators.hpp"
#include "common/AtomicFile.hpp"
#include "common/Limits.hpp"
#include "report/Json.hpp"
#include "shooting/Nodes.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::cli {

namespace {
struct SolveOptions {
  PhysicalInput input;
  int mode = 1;
  bool json = false;
  std::string shape_file;
  int samples = 201;
  shooting::ShootingOptions shooting;  // --accuracy
};

int run_solve(const SolveOptions& o) {
  const double alpha = o.input.resolved_alpha();
  if (!o.shape_file.empty()) ensure_writable_file(o.shape_file);
  const shooting::ShootingSolver solver(o.shooting);
  const shooting::Equilibrium e = solver.solve(alpha, o.mode, o.samples);
  if (!o.shape_file.empty()) {
    write_file_atomically(o.shape_file, [&](std::ostream& out) { report::write_shape_csv(out, e); });
  }
  nlohmann::ordered_json j = report::to_json(e);
  if (o.input.si_given()) j["si"] = report::to_si_json(e, o.input.scales);
  report::add_nodes_json(j, shooting::find_nodes(solver, e));
  std::cout << (o.json ? report::dump(j) : report::text_table(j));
  return 0;
}
}  // namespace

void register_solve(CLI::App& app, Action& action) {
  auto options = std::make_shared<SolveOptions>();
  auto* cmd = app.add_subcommand("solve", "One relative equilibrium of the planar helicoseir by shooting");
  options->input.add_options(cmd);
  cmd->add_option("--mode", options->mode, "mode n >= 1 (y has n-1 sign changes; default 1); needs alpha > alpha_n")
      ->transform(integer_in(1, 1000000));
  cmd->add_flag("--json", options->json, "print one JSON object (dimensionless values, SI under \"si\")");
  cmd->add_option("--shape", options->shape_file, "write the shape as CSV: s,x,y (per l), phi (rad), tension (per mu g l)");
  cmd->add_option("--samples", options->samples, "shape points equally spaced in s, 2 to 100000 (default 201)")
      ->transform(integer_in(2, kMaxSamples));
  add_accuracy_option(cmd, options->shooting.accuracy, "y_free");
  cmd->callback([options, &action] { action = [options] { return run_solve(*options); }; });
}

}  // namespace helicoseir::cli
