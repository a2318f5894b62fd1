#pragma once
// The paper end to end into one folder: critical values, the paper's two shapes, the bifurcation diagram,
// the stability of every branch, the paper's cases in space, the simulations of Figs. 4 and 5 and the
// comparison with data, each stage a library call that writes its files and returns its section of report.md.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ancf/EquilibriumStability.hpp"
#include "compare/DataFile.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {

struct ReproductionSettings {
  shooting::ShootingOptions shooting;  // the paper's shapes, the diagram and the simulations' start shapes
  shooting::ShootingOptions stability_seed = ancf::seed_shooting_options();  // the stability sweep's seeds
  std::vector<compare::DataPoint> comparison_data;  // checked beforehand (read_checked_data, parse_checked_data)
  std::string comparison_name;                      // their file, as messages and report.md name it
};

struct ReproductionStage {
  std::string name;  // what it does, for progress
  // Writes the stage's files under the output folder and returns its section of report.md; throws
  // ConvergenceError when the stage fails (the whole reproduction fails with it).
  std::function<std::string(const std::filesystem::path& out)> run;
};

// The title and preamble of report.md; the stages' sections follow in order.
std::string reproduction_preamble();
std::vector<ReproductionStage> reproduction_stages(const ReproductionSettings& settings);

}  // namespace helicoseir::report
