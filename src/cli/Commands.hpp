#pragma once
// The command line is a thin layer: each command parses its options, validates them, calls the stages
// and writes results. Each file registers one subcommand; main() maps errors to exit codes.
#include <CLI/CLI.hpp>
#include <functional>

namespace helicoseir::cli {

// The selected subcommand's work; returns the process exit code.
using Action = std::function<int()>;

void register_critical(CLI::App& app, Action& action);
void register_solve(CLI::App& app, Action& action);
void register_diagram(CLI::App& app, Action& action);
void register_compare(CLI::App& app, Action& action);
void register_reproduce(CLI::App& app, Action& action);
void register_simulate(CLI::App& app, Action& action);
void register_stability(CLI::App& app, Action& action);

}  // namespace helicoseir::cli
