// The diagram's files from one computed diagram (modes 1-5 to alpha = 200, labels at 2, 14.7 and 40.8):
// the CSVs parse with their documented headers, the shapes figure plots exactly the rows of shapes.csv,
// the figures are real PNG and SVG files when gnuplot is there, and the summary counts what the diagram has.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

#include "common/TestFiles.hpp"
#include "report/DiagramReport.hpp"
#include "shooting/NormalForm.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {
namespace {
namespace fs = std::filesystem;

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

bool is_number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(v);
}

class DiagramReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    continuation::DiagramSettings settings;
    settings.labels = {2, 14.7, 40.8};
    diagram_ = new continuation::BifurcationDiagram(continuation::compute_diagram(settings));
  }
  static void TearDownTestSuite() { delete diagram_; }
  static const continuation::BifurcationDiagram& d() { return *diagram_; }
  static continuation::BifurcationDiagram* diagram_;
};
continuation::BifurcationDiagram* DiagramReport::diagram_ = nullptr;

TEST_F(DiagramReport, BranchesCsvHasTheHeaderAndNumericRows) {
  const auto rows = parse_csv(branches_csv(d()));
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(d().point_count()) + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"mode", "alpha", "tau_free", "y_free", "x_free", "t_top",
                                                "phi_top_deg", "top_tension", "step", "newton_iterations"}));
  std::set<std::string> modes;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << "row " << i;
    for (const auto& f : rows[i]) EXPECT_TRUE(is_number(f)) << "row " << i << ": " << f;
    modes.insert(rows[i][0]);
  }
  EXPECT_EQ(modes, (std::set<std::string>{"0", "1", "2", "3", "4", "5"}));
}

TEST_F(DiagramReport, SpecialPointsCsvListsBranchAndLabelledPoints) {
  const auto rows = parse_csv(special_points_csv(d()));
  EXPECT_EQ(rows[0], (std::vector<std::string>{"type", "mode", "alpha", "tau_free", "y_free", "t_top", "phi_top_deg"}));
  int bp = 0, uz = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    for (std::size_t k = 1; k < 7; ++k) EXPECT_TRUE(is_number(rows[i][k])) << rows[i][k];
    bp += rows[i][0] == "BP";
    uz += rows[i][0] == "UZ";
    EXPECT_TRUE(rows[i][0] == "BP" || rows[i][0] == "UZ") << rows[i][0];
  }
  EXPECT_EQ(bp, 9);  // every alpha_n below alpha_max = 200 (alpha_9 = 187.6, alpha_10 = 231.5)
  EXPECT_EQ(uz, 1 + 2 + 4);  // alpha = 2: mode 1; 14.7: modes 1-2; 40.8: modes 1-4
}

// One panel per labelled alpha; its curves' row ranges (`every ::first::last`, rows after the header
// counted from 0) follow each other without gap or overlap and end at the last row of shapes.csv.
TEST_F(DiagramReport, ShapesFigurePlotsEveryRowOfShapesCsvOnce) {
  const output::Figure f = shapes_figure(d());
  ASSERT_EQ(f.data.size(), 1u);
  EXPECT_EQ(f.data[0].name, "shapes.csv");
  const auto rows = parse_csv(f.data[0].content);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"alpha", "mode", "s", "x", "y"}));
  EXPECT_EQ(rows.size(), 7u * 201 + 1);  // 7 labelled points of 201 shape samples
  EXPECT_NE(f.script.find("set multiplot layout 1,3"), std::string::npos) << f.script;
  const std::regex range("every ::([0-9]+)::([0-9]+)");
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // panels come in alpha order, rows in point order
  for (std::sregex_iterator m(f.script.begin(), f.script.end(), range), end; m != end; ++m) {
    ranges.emplace_back(std::stoul((*m)[1]), std::stoul((*m)[2]));
  }
  std::sort(ranges.begin(), ranges.end());
  ASSERT_EQ(ranges.size(), 7u);
  std::size_t next = 0;
  for (const auto& [first, last] : ranges) {
    EXPECT_EQ(first, next);
    next = last + 1;
  }
  EXPECT_EQ(next, rows.size() - 1);
}

TEST_F(DiagramReport, OverlayAddsItsDataAndPlotClauses) {
  const DiagramOverlay overlay{{{"points.csv", "alpha,y_free\n10,0.5\n"}}, {"'points.csv' using 1:2 with points"}};
  const output::Figure f = diagram_figure(d(), true, "comparison", overlay);
  EXPECT_EQ(f.name, "comparison");
  ASSERT_EQ(f.data.size(), 3u);
  EXPECT_EQ(f.data[0].name, "branches.csv");
  EXPECT_EQ(f.data[1].name, "special_points.csv");
  EXPECT_EQ(f.data[2].name, "points.csv");
  EXPECT_NE(f.script.find("set logscale x"), std::string::npos);
  EXPECT_NE(f.script.find(", \\\n  'points.csv' using 1:2 with points\n"), std::string::npos) << f.script;
  EXPECT_EQ(f.script.find("folds (LP)"), std::string::npos);  // no fold on these branches
}

TEST_F(DiagramReport, WritesTheTablesFiguresAndScripts) {
  const fs::path dir = test::fresh_dir("diagram-report");
  const std::vector<std::string> written = write_diagram(dir, d(), {.shapes = true, .log_alpha = false});
  const bool drawn = std::find(written.begin(), written.end(), "diagram.png") != written.end();
  std::vector<std::string> sorted = written;  // exactly the folder's files: they make the "wrote" line
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, test::names(dir));
  EXPECT_EQ(test::read(dir / "branches.csv"), branches_csv(d()));
  EXPECT_EQ(test::read(dir / "special_points.csv"), special_points_csv(d()));
  EXPECT_EQ(test::read(dir / "shapes.csv"), shapes_csv(d()));
  EXPECT_NE(test::read(dir / "diagram.gp").find("set xlabel"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "shapes.gp"));
  // Without gnuplot the figures are not drawn (data and scripts still are); with it, both formats are.
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  EXPECT_EQ(drawn, gnuplot);
  for (const char* name : {"diagram", "shapes"}) {
    if (!gnuplot) {
      EXPECT_FALSE(fs::exists(dir / (std::string(name) + ".png"))) << name;
      continue;
    }
    EXPECT_EQ(test::read(dir / (std::string(name) + ".png")).substr(0, 4), "\x89PNG") << name;
    const std::string svg = test::read(dir / (std::string(name) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
  }
  fs::remove_all(dir);
}

TEST_F(DiagramReport, SummaryCountsThePointsAndNamesTheFilesWritten) {
  const std::string points = std::to_string(d().point_count());
  const std::vector<output::Figure> figures = {diagram_figure(d(), false, "diagram"), shapes_figure(d())};
  EXPECT_EQ(diagram_summary(d(), 1.25, "out", output::written_files(figures, true)),
            "diagram: 6 branches (vertical state and 5 modes), " + points +
                " points, 9 BP, 0 LP, 7 UZ in 1.25 s; wrote out/{branches.csv,special_points.csv,diagram.gp,diagram.png,"
                "diagram.svg,diagram.pdf,shapes.csv,shapes.gp,shapes.png,shapes.svg,shapes.pdf}\n");
  EXPECT_EQ(diagram_summary(d(), 2, "o", output::written_files({figures[0]}, false)),
            "diagram: 6 branches (vertical state and 5 modes), " + points +
                " points, 9 BP, 0 LP, 7 UZ in 2 s; wrote o/{branches.csv,special_points.csv,diagram.gp}\n");
}

// diagram --onset: the law's curve starts at each branch point with y = 0, follows the shooting solutions
// near it far better than its leading term does (the d_n term is right) and ends where
// |d_n d| = 0.1; one dashed clause per mode.
TEST_F(DiagramReport, OnsetOverlayFollowsTheShootingSolutionsNearEachBranchPoint) {
  const DiagramOverlay overlay = onset_overlay(d());
  ASSERT_EQ(overlay.data.size(), 1u);
  EXPECT_EQ(overlay.data[0].name, "onset_law.csv");
  EXPECT_EQ(overlay.plots.size(), d().branches.size() - 1);
  const auto rows = parse_csv(overlay.data[0].content);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"mode", "alpha", "y_free_law"}));
  ASSERT_EQ(rows.size(), 1 + 41 * (d().branches.size() - 1));
  const shooting::ShootingSolver solver;
  for (std::size_t b = 1; b < d().branches.size(); ++b) {
    const int mode = d().branches[b].mode;
    const double alpha_n = d().branches[b].points.front().equilibrium.alpha;
    const auto& first = rows[1 + 41 * (b - 1)];
    EXPECT_EQ(std::stoi(first[0]), mode);
    EXPECT_NEAR(std::stod(first[1]), alpha_n, 1e-13 * alpha_n);
    EXPECT_EQ(std::stod(first[2]), 0.0);
    const double d_n = shooting::pitchfork_coefficients(mode).onset_correction;
    for (int k = 1; k <= 3; ++k) {
      const auto& row = rows[1 + 41 * (b - 1) + k];
      const double distance = std::stod(row[1]) - alpha_n;
      const double y = solver.solve(std::stod(row[1]), mode).y_free;
      // The leading term alone is off by |d_n d|; with d_n the law must be far closer (measured 0.002 to 0.016 of it).
      EXPECT_LT(std::abs(std::stod(row[2]) / y - 1.0), 0.05 * std::abs(d_n * distance)) << "mode " << mode << ", sample " << k;
    }
    const double reach = std::stod(rows[41 * b][1]) - alpha_n;
    EXPECT_NEAR(std::abs(d_n) * reach, 0.1, 1e-9) << "mode " << mode;
  }
}

}  // namespace
}  // namespace helicoseir::report
