// `helicoseir compare --data FILE.csv`: the model against published or measured points (format in
// compare/DataFile.hpp): residuals.csv and the diagram with the data overlaid (report/ComparisonReport.hpp).
#include <iostream>
#include <optional>
#include <string>

#include "cli/Commands.hpp"
#include "common/AtomicFile.hpp"
#include "common/Progress.hpp"
#include "report/ComparisonReport.hpp"

namespace helicoseir::cli {

namespace {

struct CompareOptions {
  std::optional<std::string> data;  // none: the shipped example (compiled in)
  std::string out = ".";
  bool log_alpha = false;
  bool quiet = false;
};

int run_compare(const CompareOptions& o) {
  const report::ComparisonData data = report::comparison_data(o.data);
  ensure_writable_directory(o.out);
  OutputRun outputs(o.out);
  const Progress progress(o.quiet);
  const compare::Comparison c = compare::compare(data.points, data.name, [&](const std::string& m) { progress.update(m); });
  progress.update("writing figures");
  const std::vector<std::string> written = report::write_comparison(o.out, c, o.log_alpha);
  outputs.commit();
  progress.finish();
  std::cout << report::comparison_summary(c, data.name, o.out, written);
  return 0;
}

}  // namespace

void register_compare(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand("compare",
                                 "Compare the model with published or measured points: residuals table and the "
                                 "diagram with the data overlaid");
  cmd->add_option("--data", options->data,
                  "CSV with header source,mode,alpha,quantity,value[,uncertainty]; quantity one of tau_free, "
                  "y_free, x_free, t_top, phi_top_deg, top_tension (at alpha) or alpha_critical (alpha empty) "
                  "(default: the shipped example-comparison.csv, compiled into the binary)");
  cmd->add_option("--out", options->out, "output folder, created if needed (default: the current folder)");
  cmd->add_flag("--log-alpha", options->log_alpha, "logarithmic alpha axis in comparison.png/.svg");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_compare(*options); }; });
}

}  // namespace helicoseir::cli
