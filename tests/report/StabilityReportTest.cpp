#include "report/StabilityReport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "ancf/EquilibriumStability.hpp"
#include "chain/PaperCases.hpp"

namespace helicoseir::report {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // getline drops an empty last field
  return fields;
}

ancf::EquilibriumStability point(int mode, double alpha, std::vector<double> eigenvalues) {
  ancf::EquilibriumStability p;
  p.mode = mode;
  p.alpha = alpha;
  p.modal.unstable_count = static_cast<int>(std::count_if(eigenvalues.begin(), eigenvalues.end(),
                                                          [](double v) { return v < 0.0; }));
  p.modal.inertia_unstable = p.modal.unstable_count;
  p.modal.eigenvalues = std::move(eigenvalues);
  return p;
}

// Mode 2 from its branch point alpha_2 = 7.34: one stable point, two unstable ones, one flagged twice.
std::vector<ancf::BranchStability> mode2_branch() {
  ancf::BranchStability b;
  b.mode = 2;
  b.alpha_start = 7.34;
  b.points = {point(2, 8.0, {0.5, 3.0}), point(2, 10.0, {-1.0, 2.0}), point(2, 12.0, {-2.0, 1.0})};
  b.points[2].locking_suspected = true;
  b.points[2].count_mismatch = true;
  b.points[2].warnings = {"locking", "count mismatch"};
  return {b};
}

StabilityReportSettings two_eigenvalues() {
  StabilityReportSettings s;
  s.analysis.stability.eigenvalues = 2;
  return s;
}

TEST(StabilityCsv, OneRowPerPointWithTheHeadersColumns) {
  const auto rows = lines_of(stability_csv(mode2_branch(), two_eigenvalues()));
  ASSERT_EQ(rows.size(), 1u + 3u);
  const std::size_t columns = fields_of(rows[0]).size();
  EXPECT_EQ(columns, 7u + 2u + 3u);  // mode .. inertia_unstable_count, lambda_1..2, tensions and flags
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(fields_of(rows[i]).size(), columns) << rows[i];
  EXPECT_EQ(fields_of(rows[0]).back(), "flags");
}

TEST(StabilityCsv, FlagsNameLockingAndCountMismatch) {
  const auto rows = lines_of(stability_csv(mode2_branch(), two_eigenvalues()));
  EXPECT_EQ(fields_of(rows[1]).back(), "");
  EXPECT_EQ(fields_of(rows[3]).back(), "locking;count_mismatch");
  EXPECT_EQ(fields_of(rows[2])[5], "1");  // unstable_count
}

TEST(StabilityCsv, MissingEigenvaluesLeaveEmptyColumns) {
  StabilityReportSettings s;
  s.analysis.stability.eigenvalues = 4;
  const auto rows = lines_of(stability_csv(mode2_branch(), s));
  const auto fields = fields_of(rows[1]);
  ASSERT_EQ(fields.size(), fields_of(rows[0]).size());
  EXPECT_EQ(fields[9], "");   // lambda_3
  EXPECT_EQ(fields[10], "");  // lambda_4
}

TEST(StabilityReport, CountsTheFlaggedPointsAndTheUnstableRuns) {
  const std::string md = stability_report(mode2_branch(), {}, two_eigenvalues(), true);
  EXPECT_NE(md.find("1 sweep point(s) carry warnings"), std::string::npos) << md;
  EXPECT_NE(md.find("| 8 | 8 | 0 |"), std::string::npos) << md;    // the stable run
  EXPECT_NE(md.find("| 10 | 12 | 1 |"), std::string::npos) << md;  // the unstable run
  EXPECT_EQ(md.find("did not converge"), std::string::npos);
}

TEST(StabilityReport, ListsTheFailedPoints) {
  auto branches = mode2_branch();
  branches[0].failures = {{7.5, "Newton stalled"}};
  const std::string md = stability_report(branches, {}, two_eigenvalues(), true);
  EXPECT_NE(md.find("| 2 | 7.5 | Newton stalled |"), std::string::npos) << md;
  const std::string summary = failure_summary(branches, "out");
  EXPECT_NE(summary.find("1 of 4 sweep points did not converge (mode 2 at alpha 7.5)"), std::string::npos) << summary;
  EXPECT_EQ(failure_summary(mode2_branch(), "out"), "");
}

// Without rendered figures (--no-figures, or no gnuplot) report.md links the scripts, never a missing PNG;
// without a paper case inside the sweep it says what would include each.
TEST(StabilityReport, LinksOnlyFilesThatAreWritten) {
  const std::string drawn = stability_report(mode2_branch(), {}, two_eigenvalues(), true);
  EXPECT_NE(drawn.find("![diagram](diagram_stability.png)"), std::string::npos) << drawn;
  const std::string md = stability_report(mode2_branch(), {}, two_eigenvalues(), false);
  EXPECT_EQ(md.find(".png"), std::string::npos) << md;
  EXPECT_NE(md.find("[diagram (gnuplot script)](diagram_stability.gp)"), std::string::npos) << md;
  EXPECT_NE(md.find("None inside this sweep: mode 2 at alpha = 14.6789 needs --modes with 2 and --alpha-max >= "
                    "14.6789; mode 3 at alpha = 40.7747"),
            std::string::npos)
      << md;
}

// Only the paper's cases of a traced mode at alpha <= alpha_max are computed (14.6789 for mode 2, 40.7747 for 3).
TEST(PaperCases, OnlyThoseInsideTheSweep) {
  const auto cases_of = [](std::vector<int> modes, double alpha_max) {
    ancf::SweepOptions sweep;
    sweep.modes = std::move(modes);
    sweep.alpha_max = alpha_max;
    std::vector<int> found;
    for (const PaperCaseStability& c : analyze_paper_cases(sweep)) {
      EXPECT_DOUBLE_EQ(c.result.alpha, c.paper.alpha());
      EXPECT_EQ(c.result.mode, c.paper.mode);
      found.push_back(c.paper.mode);
    }
    return found;
  };
  EXPECT_EQ(cases_of({0, 1, 2}, 10.0), std::vector<int>{});
  EXPECT_EQ(cases_of({0, 1, 2}, 14.6), std::vector<int>{});
  EXPECT_EQ(cases_of({0, 1, 2}, 50.0), std::vector<int>{2});
  EXPECT_EQ(cases_of({0, 3}, 50.0), std::vector<int>{3});
  EXPECT_EQ(cases_of({0, 1, 2, 3}, 40.0), std::vector<int>{2});
  EXPECT_EQ(cases_of({0, 1, 2, 3}, 50.0), (std::vector<int>{2, 3}));
}

// stability --eigenvectors in the plane: every written shape is an eigenvector. The CSV's dx, dy are read
// back and compared with the node displacements of eigenvectors v whose residual |K v - lambda M v| is at
// most 1e-7 (|lambda| + alpha + 1) |M v| and v^T M v = 1 (K, M rebuilt here); dx_unit, dy_unit are the same shape with largest
// nodal displacement 1; as many listed eigenvalues are negative as the point has unstable directions (1
// for form 2 at alpha = 14.6789).
TEST(PlanarEigenvectors, WrittenShapesSatisfyTheEigenproblem) {
  ancf::AnalysisOptions analysis;
  analysis.elements = 16;
  analysis.stability.eigenvalues = 4;
  const double alpha = chain::kPaperCases[0].alpha();
  const ancf::EquilibriumStability r = ancf::analyze_mode(alpha, 2, analysis);
  const auto model = ancf::make_model(alpha, analysis);
  const Eigen::SparseMatrix<double> k_matrix = model.tangent_stiffness(r.q);
  const auto rows = lines_of(planar_eigenvector_csv(r, analysis));
  EXPECT_EQ(rows[0], "k,lambda,s,x,y,dx,dy,dx_unit,dy_unit");
  const std::size_t nodes = static_cast<std::size_t>(analysis.elements) + 1;
  ASSERT_EQ(rows.size(), 1 + nodes * static_cast<std::size_t>(r.modal.eigenvectors.cols()));
  int negative = 0;
  for (Eigen::Index k = 0; k < r.modal.eigenvectors.cols(); ++k) {
    const Eigen::VectorXd v = r.modal.eigenvectors.col(k);
    const double lambda = r.modal.eigenvalues[k];
    const Eigen::VectorXd kv = k_matrix * v;
    const Eigen::VectorXd mv = model.mass() * v;
    // Shift-invert converges relative to the distance from its shift, -(alpha + 1) g/l (K's axial part, of
    // order EA, does not set the scale): the residual within 1e-7 of it.
    EXPECT_LT((kv - lambda * mv).norm(), 1e-7 * (std::abs(lambda) + alpha + 1.0) * mv.norm()) << k << ' ' << lambda;
    EXPECT_NEAR(v.dot(model.mass() * v), 1.0, 1e-10) << k;
    const auto shape = model.node_positions(v);
    double largest = 0.0, largest_unit = 0.0;
    for (std::size_t i = 0; i < nodes; ++i) {
      const auto f = fields_of(rows[1 + static_cast<std::size_t>(k) * nodes + i]);
      ASSERT_EQ(f.size(), 9u);
      EXPECT_EQ(std::stoi(f[0]), k + 1);
      EXPECT_NEAR(std::stod(f[1]), lambda, 1e-14 * std::abs(lambda));
      EXPECT_NEAR(std::stod(f[2]), static_cast<double>(i) / analysis.elements, 1e-15);
      // The sign is the CSV's own (largest component positive): compare up to it.
      const double sign = std::stod(f[5]) * shape[i][0] + std::stod(f[6]) * shape[i][1] < 0.0 ? -1.0 : 1.0;
      EXPECT_NEAR(sign * std::stod(f[5]), shape[i][0], 1e-13) << k << ' ' << i;
      EXPECT_NEAR(sign * std::stod(f[6]), shape[i][1], 1e-13) << k << ' ' << i;
      largest = std::max(largest, shape[i].norm());
      largest_unit = std::max(largest_unit, std::hypot(std::stod(f[7]), std::stod(f[8])));
    }
    EXPECT_NEAR(largest_unit, 1.0, 1e-14);
    negative += lambda < 0.0 ? 1 : 0;
  }
  EXPECT_EQ(negative, r.modal.unstable_count);
  EXPECT_EQ(negative, 1);
}

TEST(PointJson, SiValuesOnlyWithSiInput) {
  StabilityReportSettings s = two_eigenvalues();
  EXPECT_FALSE(point_json(point(2, 10.0, {-1.0, 2.0}), s).contains("si"));
  s.si = true;
  EXPECT_TRUE(point_json(point(2, 10.0, {-1.0, 2.0}), s).contains("si"));
}

TEST(PointJson, SiValuesFollowTheScales) {
  StabilityReportSettings s = two_eigenvalues();
  s.scales = {.length = 2.0, .gravity = 9.81};
  s.si = true;
  const auto j = point_json(point(2, 10.0, {-1.0, 2.0}), s);
  EXPECT_DOUBLE_EQ(j["si"]["omega_rad_s"].get<double>(), s.scales.omega_from_alpha(10.0));
  EXPECT_EQ(j["si"]["divergence_rates_per_s"].size(), 1u);
  EXPECT_EQ(j["si"]["frequencies_hz"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["si"]["eigenvalues_per_s2"][0].get<double>(), -9.81 / 2.0);
}

TEST(PaperCases, TheChainOfSectionFour) {
  EXPECT_DOUBLE_EQ(chain::kPaperChain.density, 0.0785);
  EXPECT_DOUBLE_EQ(chain::kPaperChain.axial_stiffness, 1e5);
  EXPECT_NEAR(chain::kPaperChain.axial_stiffness / (chain::kPaperChain.density * chain::kPaperChain.gravity * chain::kPaperChain.length),
              1.3e5, 0.01e5);
  EXPECT_EQ(chain::kPaperCases[0].mode, 2);
  EXPECT_EQ(chain::kPaperCases[1].mode, 3);
}

TEST(PaperCases, AlphaFollowsFromOmega) {
  EXPECT_DOUBLE_EQ(chain::kPaperCases[0].alpha(), 12.0 * 12.0 / 9.81);  // 14.6789
  EXPECT_DOUBLE_EQ(chain::kPaperCases[1].alpha(), 20.0 * 20.0 / 9.81);  // 40.7747
  for (const chain::PaperCase& c : chain::kPaperCases) EXPECT_DOUBLE_EQ(chain::kPaperChain.scales().omega_from_alpha(c.alpha()), c.omega);
}

}  // namespace
}  // namespace helicoseir::report
