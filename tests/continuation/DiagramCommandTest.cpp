// `helicoseir diagram` end to end: the files exist, the CSVs parse with the documented headers, and the
// figures are real PNG and SVG files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "cli/DiagramCommand.hpp"
#include "common/Errors.hpp"

namespace helicoseir::cli {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

class DiagramCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("helicoseir-diagram-test-" + std::to_string(::getpid()));
    DiagramOptions o;
    o.at = {2, 14.7, 40.8};
    o.out = dir_.string();
    o.quiet = true;
    ASSERT_EQ(run_diagram(o), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path DiagramCommand::dir_;

TEST_F(DiagramCommand, BranchesCsvHasTheHeaderAndNumericRows) {
  const auto rows = parse_csv(read(dir_ / "branches.csv"));
  ASSERT_GT(rows.size(), 50u);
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

TEST_F(DiagramCommand, SpecialPointsCsvListsBranchAndLabelledPoints) {
  const auto rows = parse_csv(read(dir_ / "special_points.csv"));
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

TEST_F(DiagramCommand, FiguresAndTheirScriptsAreWritten) {
  for (const char* name : {"diagram.gp", "shapes.gp", "shapes.csv"}) EXPECT_TRUE(fs::exists(dir_ / name)) << name;
  EXPECT_NE(read(dir_ / "diagram.gp").find("set xlabel"), std::string::npos);
  // Without gnuplot the figures are not drawn (data and scripts still are); with it, both formats are.
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    for (const char* name : {"diagram.png", "diagram.svg", "shapes.png", "shapes.svg"}) {
      EXPECT_FALSE(fs::exists(dir_ / name)) << name;
    }
    return;
  }
  for (const char* name : {"diagram", "shapes"}) {
    const std::string png = read(dir_ / (std::string(name) + ".png"));
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << name;
    const std::string svg = read(dir_ / (std::string(name) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
  }
}

TEST(DiagramModeRange, ParsesAndRejects) {
  EXPECT_EQ(parse_mode_range("1-5"), std::make_pair(1, 5));
  EXPECT_EQ(parse_mode_range("3"), std::make_pair(3, 3));
  for (const char* bad : {"3-1", "0-2", "", "-", "1-", "-3", "a-b", "1-2-3", "1.5", " 1"}) {
    EXPECT_THROW(parse_mode_range(bad), InputError) << bad;
  }
}

}  // namespace
}  // namespace helicoseir::cli
