// The comparison's files and checks from library results: the data file checked against the model's
// domain before any work, residuals.csv and the overlaid diagram, the summary naming the worst rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "common/Errors.hpp"
#include "common/TestFiles.hpp"
#include "report/ComparisonReport.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {
namespace {
namespace fs = std::filesystem;

// `text` as the file NAME in a fresh folder; returns its path.
fs::path data_file(const std::string& name, const std::string& text) {
  const fs::path path = test::fresh_dir("comparison-" + name) / name;
  std::ofstream(path) << text;
  return path;
}

std::string rejection(const fs::path& path) {
  try {
    read_checked_data(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ComparisonReport, DataIsCheckedAgainstTheModelsDomainNamingTheFileAndTheLine) {
  const fs::path absent = data_file("absent.csv", "source,mode,alpha,quantity,value\nt,1,2,y_free,0.7\nt,3,10,y_free,0.1\n");
  EXPECT_NE(rejection(absent).find("absent.csv line 3: mode 3 does not exist at alpha = 10"), std::string::npos)
      << rejection(absent);
  // The modes born below alpha = 1e4 (kMaxMode = 63), the diagram's range, and no further.
  const fs::path highest = data_file("highest.csv", "source,mode,alpha,quantity,value\nt,63,,alpha_critical,9716\n");
  EXPECT_EQ(read_checked_data(highest.string()).at(0).mode, 63);
  const fs::path beyond = data_file("beyond.csv", "source,mode,alpha,quantity,value\nt,64,,alpha_critical,1e4\n");
  EXPECT_NE(rejection(beyond).find("beyond.csv line 2: mode '64' must be an integer from 1 to 63"), std::string::npos)
      << rejection(beyond);
  for (const fs::path& p : {absent, highest, beyond}) fs::remove_all(p.parent_path());
}

// y_free rows are drawn at their alpha, alpha_critical rows on the axis; other quantities are not drawn.
TEST(ComparisonReport, WritesResidualsAndTheOverlaidDiagram) {
  const fs::path data = data_file("data.csv", "source,mode,alpha,quantity,value,uncertainty\n"
                                              "test,1,5,y_free,0.95,0.02\nexact,2,,alpha_critical,7.61781558591552,\n"
                                              "test,2,10,phi_top_deg,30,\n");
  const compare::Comparison c = compare::compare(read_checked_data(data.string()), data.string());
  const fs::path out = data.parent_path() / "out";
  fs::create_directories(out);
  std::vector<std::string> written = write_comparison(out, c, false);
  std::sort(written.begin(), written.end());  // exactly the folder's files: they make the "wrote" line
  EXPECT_EQ(written, test::names(out));
  EXPECT_EQ(test::read(out / "residuals.csv"), compare::residuals_csv(c.residuals));
  // The residual panel's columns: (data - model) / model and uncertainty / model, the model y_free from
  // shooting here, alpha_2 = j0,2^2 / 4 (A&S Table 9.5: j0,2 = 5.520078110286311).
  const double model = shooting::ShootingSolver().solve(5.0, 1).y_free;
  const double alpha_2 = 5.520078110286311 * 5.520078110286311 / 4;
  std::istringstream points(test::read(out / "comparison_points.csv"));
  std::string header, row1, row2;
  std::getline(points, header);
  std::getline(points, row1);
  std::getline(points, row2);
  EXPECT_EQ(header, "alpha,y_free,alpha_uncertainty,y_uncertainty,relative_residual,relative_uncertainty");
  double a, y, ua, uy, relative, relative_u;
  char comma;
  std::istringstream(row1) >> a >> comma >> y >> comma >> ua >> comma >> uy >> comma >> relative >> comma >> relative_u;
  EXPECT_EQ(a, 5.0);
  EXPECT_EQ(y, 0.95);
  EXPECT_NEAR(relative, (0.95 - model) / model, 1e-12);
  EXPECT_NEAR(relative_u, 0.02 / model, 1e-12);
  std::istringstream(row2) >> a >> comma >> y >> comma >> ua >> comma >> uy >> comma >> relative >> comma >> relative_u;
  EXPECT_NEAR(a, alpha_2, 1e-13 * alpha_2);
  EXPECT_NEAR(relative, (7.61781558591552 - alpha_2) / alpha_2, 1e-13);
  EXPECT_NE(test::read(out / "comparison.gp").find("using 1:5:6 with yerrorbars"), std::string::npos);
  EXPECT_NE(test::read(out / "comparison.gp").find("'comparison_points.csv' using 1:2:3:4 with xyerrorbars"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(out / "branches.csv"));
  fs::remove_all(data.parent_path());
}

TEST(ComparisonReport, WithoutDrawableRowsNoPointsAreOverlaid) {
  const fs::path data = data_file("angles.csv", "source,mode,alpha,quantity,value\ntest,2,10,phi_top_deg,30\n");
  const compare::Comparison c = compare::compare(read_checked_data(data.string()), data.string());
  write_comparison(data.parent_path(), c, true);
  EXPECT_FALSE(fs::exists(data.parent_path() / "comparison_points.csv"));
  const std::string script = test::read(data.parent_path() / "comparison.gp");
  EXPECT_EQ(script.find("comparison_points.csv"), std::string::npos);
  EXPECT_NE(script.find("set logscale x"), std::string::npos);
  fs::remove_all(data.parent_path());
}

// The worst rows by relative residual and by residual / uncertainty, from residuals known here.
TEST(ComparisonReport, SummaryNamesTheWorstRows) {
  compare::Comparison c;
  const auto residual = [](int line, std::optional<double> relative, std::optional<double> in_uncertainty) {
    compare::Residual r;
    r.data.line = line;
    r.data.quantity = compare::Quantity::TTop;  // not drawn: no comparison_points.csv
    r.relative = relative;
    r.in_uncertainty = in_uncertainty;
    return r;
  };
  c.residuals = {residual(2, 0.01, std::nullopt), residual(3, -0.5, 1.0), residual(4, 0.2, -3.0)};
  EXPECT_EQ(comparison_summary(c, "d.csv", "out", {"residuals.csv", "comparison.gp"}),
            "compare: 3 data rows from d.csv; max |relative residual| 0.5 (line 3), max |residual| / uncertainty 3 "
            "(line 4); wrote out/{residuals.csv,comparison.gp}\n");
  c.residuals = {residual(7, 0.25, std::nullopt)};
  EXPECT_EQ(comparison_summary(c, "d.csv", "o", {"residuals.csv"}),
            "compare: 1 data rows from d.csv; max |relative residual| 0.25 (line 7); wrote o/{residuals.csv}\n");
}

}  // namespace
}  // namespace helicoseir::report
