#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "cli/Commands.hpp"
#include "common/AtomicFile.hpp"
#include "common/Format.hpp"
#include "common/Progress.hpp"
#include "report/ComparisonReport.hpp"
#include "report/Reproduction.hpp"

namespace helicoseir::cli {
namespace fs = std::filesystem;

namespace {

struct ReproduceOptions {
  std::string out = "results";
  std::optional<std::string> data;  // comparison data; none: the shipped example (compiled in)
  bool quiet = false;
};

// The comparison data, read and checked before any work (InputError naming the file and the line).
void set_comparison_data(const ReproduceOptions& o, report::ReproductionSettings& settings) {
  report::ComparisonData data = report::comparison_data(o.data);
  settings.comparison_name = std::move(data.name);
  settings.comparison_data = std::move(data.points);
}

int run_reproduce(const ReproduceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = o.out;
  report::ReproductionSettings settings;
  set_comparison_data(o, settings);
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

}  // namespace

void register_reproduce(CLI::App& app, Action& action) {
  auto options = std::make_shared<ReproduceOptions>();
  auto* cmd = app.add_subcommand("reproduce", "Run the paper end to end: tables, figures and report.md in one folder");
  cmd->add_option("--out", options->out, "output folder, created if needed (default: results)");
  cmd->add_option("--data", options->data, "comparison data CSV, checked before any work (default: the shipped example)");
  cmd->add_flag("--quiet", options->quiet, "no progress on stderr");
  cmd->callback([options, &action] { action = [options] { return run_reproduce(*options); }; });
}

}  // namespace helicoseir::cli
