#pragma once
// The reports of `stability`, built from its results: the JSON of one equilibrium, and for a sweep
// stability.csv, the diagram with stable parts solid and unstable parts dashed, the eigenvalues against
// alpha, the unstable eigenvectors of the paper's cases inside the sweep and report.md.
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
// The ANCF elements of `stability --3d` (and reproduce's chain in space) without --elements: 128, or 256 above
// alpha = 100. The flutter windows' edges need the finer mesh: 64 elements leave them up to 4.1e-4 from
// the converged edges, 128 within 4e-5 (README, mesh convergence in space).
int default_elements_in_space(double alpha);
// The lumped chain's beads without --elements. Not fewer: at mode n's branch point two rotating-frame frequencies
// omega - W_(n-m) and W_(n+m) - omega of opposite Krein signature nearly coincide (the zeros of J0 are nearly
// evenly spaced; for n = 5, m = 1 the continuum's W_6 + W_4 - 2 W_5 is 3.8e-4), and the beads lower W_(n+m)
// at second order in 1/N: on 400 and 800 beads that reverses the pair, which then collides on the bent branch
// (400 beads: a false window [55.738, 55.822] of mode 5); on 1600 every pair of modes 2-5 keeps the continuum's
// order (tests/lumped). There the window map of modes 1-5 to alpha = 60 has the ANCF cable's windows, edges
// within 1.5e-3, at 2.1 times the sweep time of 400 beads (README, the lumped cross-check). Not more either:
// on 3200 the stiff springs' round-off (EA / h = 3.2e9) moves the edges off by up to 3.7e-3 again.
inline constexpr int kDefaultBeads = 1600;

// One equilibrium: eigenvalues in g/l; with SI input (settings.si) the SI values under "si".
nlohmann::ordered_json point_json(const ancf::EquilibriumStability& point, const StabilityReportSettings& settings);
// The listed eigenvectors of one equilibrium in the plane as CSV (stability --eigenvectors FILE): one row per
// node and eigenvector, k,lambda,s,x,y,dx,dy,dx_unit,dy_unit: the nodal displacements mass-normalized
// (v^T M v = 1 over all coordinates, slopes included; the largest component positive) and the same shape
// scaled so that its largest nodal displacement is 1 (for plotting). `analysis` as the point was analysed with.
std::string planar_eigenvector_csv(const ancf::EquilibriumStability& point, const ancf::AnalysisOptions& analysis);
// The SI values of one equilibrium for the scales: omega, eigenvalues in 1/s^2, frequencies, divergence rates.
nlohmann::ordered_json si_json(const ancf::EquilibriumStability& point, const PhysicalScales& scales);

// One row per sweep point, eigenvalue columns lambda_1 .. lambda_<eigenvalues>, the flags last.
std::string stability_csv(const std::vector<ancf::BranchStability>& branches, const StabilityReportSettings& settings);

struct PaperCaseStability {
  chain::PaperCase paper;
  ancf::EquilibriumStability result;
};
// The paper's cases inside the sweep (a mode it traces, alpha <= its alpha_max), analysed with its analysis:
// a sweep of other modes or a shorter range computes and writes none of them.
std::vector<PaperCaseStability> analyze_paper_cases(const ancf::SweepOptions& sweep);

// report.md; `drawn`: the figures were rendered (else it links their scripts, not missing PNGs).
std::string stability_report(const std::vector<ancf::BranchStability>& branches,
                             const std::vector<PaperCaseStability>& cases, const StabilityReportSettings& settings,
                             bool drawn);

// Empty when every sweep point converged; else which did not, for the error that ends the command.
std::string failure_summary(const std::vector<ancf::BranchStability>& branches, const std::string& dir);

// Writes stability.csv, diagram_stability.*, eigenvalues.*, for the paper's cases inside `sweep` (if any)
// unstable_modes.*, and report.md into `dir`; returns the names of the files written.
std::vector<std::string> write_stability_outputs(const std::filesystem::path& dir,
                                                 const std::vector<ancf::BranchStability>& branches,
                                                 const ancf::SweepOptions& sweep,
                                                 const StabilityReportSettings& settings);

// "stability: B branches, P points; wrote OUT/{...}" and a newline: `written` as write_stability_outputs
// returned it.
std::string stability_summary(const std::vector<ancf::BranchStability>& branches, const std::string& out,
                              const std::vector<std::string>& written);

}  // namespace helicoseir::report
