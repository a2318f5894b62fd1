#include "cli/ReproduceCommand.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/Commands.hpp"
#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "report/ComparisonReport.hpp"
#include "report/Reproduction.hpp"

namespace helicoseir::cli {
namespace fs = std::filesystem;

namespace {

// The comparison data, read and checked before any work (InputError naming the file and the line): a
// file given with --data must be valid; the shipped example, the default, is absent when the binary runs
// away from its source tree, and the comparison is then skipped.
std::optional<std::string> checked_comparison_data(const ReproduceOptions& o) {
  if (!o.data && !fs::exists(HELICOSEIR_EXAMPLE_DATA)) return std::nullopt;
  const std::string path = o.data.value_or(HELICOSEIR_EXAMPLE_DATA);
  report::read_checked_data(path);
  return path;
}

}  // namespace

int run_reproduce(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out;
  report::ReproductionSettings settings;
  settings.comparison_data = checked_comparison_data(o);
  settings.missing_data = HELICOSEIR_EXAMPLE_DATA;
  ensure_writable_directory(out);
  OutputRun outputs(out);  // every stage's files are renamed together at the end
  const Progress progress(o.quiet);
  std::string report = report::reproduction_preamble();
  for (const report::ReproductionStage& stage : report::reproduction_stages(settings)) {
    progress.update(stage.name);
    report += stage.run(out);
  }
  write_file_atomically(out / "report.md", report);
  outputs.commit();
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "reproduce: results in " << out.string() << "/report.md (" << format_number(seconds, 3) << " s)\n";
  return 0;
}

void register_reproduce(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand("reproduce", "Run the paper end to end: tables, figures and report.md in one folder");
  cmd->add_option("--out", options->out, "output folder (created if needed)");
  cmd->add_option("--data", options->data, "comparison data CSV, checked before any work (default: the shipped example)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_reproduce(*options); }; });
}

}  // namespace helicoseir::cli
