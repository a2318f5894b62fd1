#pragma once
// The reports of `stability`, built from its results: the JSON of one equilibrium, and for a sweep
// stability.csv, the diagram with stable parts solid and unstable parts dashed, the eigenvalues against
// alpha, the unstable eigenvectors of the paper's two cases and report.md.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ancf/StabilitySweep.hpp"
#include "common/Scales.hpp"
#include "chain/PaperCases.hpp"

namespace helicoseir::report {

// What the reports need besides the results: the scales of the SI values, and the analysis the results
// came from (its eigenvalue count sets the table columns, its mesh, stiffnesses and strain form head
// report.md, and the paper's cases are analysed with it).
struct StabilityReportSettings {
  PhysicalScales scales;
  ancf::AnalysisOptions analysis;
  bool si = false;  // SI input (a rate in rad/s): one point's JSON adds "si"
};

// The elements of `stability` without --elements: 64, or 256 above alpha = 100, where high modes turn too
// sharply for 64 elements (see README, statics).
int default_elements(double alpha);
// The lumped chain's beads without --elements: its edges of the flutter windows converge at second order in
// 1/N, and on 400 beads they agree with the ANCF cable's within 1e-2 (tests/lumped/LumpedAgreementTest).
inline constexpr int kDefaultBeads = 400;

// One equilibrium: eigenvalues in g/l; with SI input (settings.si) the SI values under "si".
nlohmann::ordered_json point_json(const ancf::EquilibriumStability& point, const StabilityReportSettings& settings);
// The SI values of one equilibrium for the scales: omega, eigenvalues in 1/s^2, frequencies, divergence rates.
nlohmann::ordered_json si_json(const ancf::EquilibriumStability& point, const PhysicalScales& scales);

// One row per sweep point, eigenvalue columns lambda_1 .. lambda_<eigenvalues>, the flags last.
std::string stability_csv(const std::vector<ancf::BranchStability>& branches, const StabilityReportSettings& settings);

struct PaperCaseStability {
  chain::PaperCase paper;
  ancf::EquilibriumStability result;
};
std::vector<PaperCaseStability> analyze_paper_cases(const ancf::AnalysisOptions& analysis);

std::string stability_report(const std::vector<ancf::BranchStability>& branches,
                             const std::vector<PaperCaseStability>& cases, const StabilityReportSettings& settings);

// Empty when every sweep point converged; else which did not, for the error that ends the command.
std::string failure_summary(const std::vector<ancf::BranchStability>& branches, const std::string& dir);

// Writes stability.csv, diagram_stability.*, eigenvalues.*, unstable_modes.* and report.md into `dir`.
void write_stability_outputs(const std::filesystem::path& dir, const std::vector<ancf::BranchStability>& branches,
                             const StabilityReportSettings& settings);

}  // namespace helicoseir::report
