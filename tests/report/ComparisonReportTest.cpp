// The comparison's files and checks from library results: the data file checked against the model's
// domain before any work, residuals.csv and the overlaid diagram, the summary naming the worst rows.
#include <gtest/gtest.h>

#include <fstream>

#include "common/Errors.hpp"
#include "common/TestFiles.hpp"
#include "report/ComparisonReport.hpp"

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
  write_comparison(out, c, false);
  EXPECT_EQ(test::read(out / "residuals.csv"), compare::residuals_csv(c.residuals));
  EXPECT_EQ(test::read(out / "comparison_points.csv"),
            "alpha,y_free,alpha_uncertainty,y_uncertainty\n5,0.95,0,0.02\n7.61781558591552,0,0,0\n");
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
    r.relative = relative;
    r.in_uncertainty = in_uncertainty;
    return r;
  };
  c.residuals = {residual(2, 0.01, std::nullopt), residual(3, -0.5, 1.0), residual(4, 0.2, -3.0)};
  EXPECT_EQ(comparison_summary(c, "d.csv", "out"),
            "compare: 3 data rows from d.csv; max |relative residual| 0.5 (line 3), max |residual| / uncertainty 3 "
            "(line 4); wrote out/{residuals.csv,comparison.png,comparison.svg}\n");
  c.residuals = {residual(7, 0.25, std::nullopt)};
  EXPECT_EQ(comparison_summary(c, "d.csv", "o"),
            "compare: 1 data rows from d.csv; max |relative residual| 0.25 (line 7); wrote "
            "o/{residuals.csv,comparison.png,comparison.svg}\n");
}

}  // namespace
}  // namespace helicoseir::report
