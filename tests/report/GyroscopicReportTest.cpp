// The report of one equilibrium in space (stability --3d): its numbers are the library's, the vertical
// state's frequencies are the continuum's (Bessel zeros from GSL, not from the tool), the verdicts of issue 12
// (mode 1 stable, mode 2 flutter at alpha = 20, Kelvin-Tait-Chetaev with damping), SI only with SI input, and
// the table is aligned.
#include "report/GyroscopicReport.hpp"
#include "report/GyroscopicSweepReport.hpp"

#include <gtest/gtest.h>
#include <gsl/gsl_sf_bessel.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "common/Errors.hpp"
#include "common/TestFiles.hpp"
#include "output/Figure.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::report {
namespace {

GyroscopicReportSettings settings_with(double damping = 0.0, bool si = false) {
  GyroscopicReportSettings s;
  s.si = si;
  s.gyroscopic.damping = damping;
  return s;
}

// Of the listed eigenvalues, the distance of the nearest imaginary part to `frequency`.
double nearest_imaginary(const nlohmann::ordered_json& eigenvalues, double frequency) {
  double error = INFINITY;
  for (const auto& l : eigenvalues) error = std::min(error, std::abs(l[1].get<double>() - frequency));
  return error;
}

// Below alpha_1 the vertical state turns at the rotating-frame frequencies |W_k - omega| and W_k + omega,
// W_k = (j0k / 2) sqrt(g/l): on the default mesh (64 elements) to 1e-3, every eigenvalue on the axis.
TEST(GyroscopicReport, VerticalStateHasTheBesselFrequencies) {
  const double alpha = 1.0, omega = std::sqrt(alpha);
  GyroscopicReportSettings s = settings_with();
  s.gyroscopic.eigenvalues = 16;
  const nlohmann::ordered_json j = gyroscopic_json(analyze_gyroscopic_point(alpha, 0, s), s);
  EXPECT_EQ(j["verdict"], "stable");
  EXPECT_EQ(j["max_real_part"], 0.0);
  EXPECT_TRUE(j["flutter_frequency"].is_null());
  EXPECT_EQ(j["symmetry_removed"], false);
  EXPECT_EQ(j["negative_in_plane"], 0);
  EXPECT_EQ(j["negative_out_of_plane"], 0);
  for (const auto& l : j["eigenvalues"]) EXPECT_EQ(l[0].get<double>(), 0.0) << l;
  for (const int k : j["krein"]) EXPECT_NE(k, 0);
  for (int k = 1; k <= 3; ++k) {
    const double w = gsl_sf_bessel_zero_J0(k) / 2.0;
    EXPECT_LT(nearest_imaginary(j["eigenvalues"], std::abs(w - omega)), 1e-3) << "k = " << k;
    EXPECT_LT(nearest_imaginary(j["eigenvalues"], w + omega), 1e-3) << "k = " << k;
  }
}

// The JSON holds the library's spectrum of the same equilibrium, found here another way (the statics of the
// cable in space from the shooting seed, where the report takes the planar statics embedded at z = 0).
TEST(GyroscopicReport, JsonIsTheLibrarySpectrum) {
  const double alpha = 14.6789;
  const GyroscopicReportSettings s = settings_with();
  const nlohmann::ordered_json j = gyroscopic_json(analyze_gyroscopic_point(alpha, 2, s), s);

  const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, 2);
  const auto model = ancf::make_model<3>(alpha, s.analysis);
  const gyroscopic::GyroscopicSpectrum library =
      gyroscopic::gyroscopic_spectrum(model, ancf::analyze_equilibrium(model, e, s.analysis).q, s.gyroscopic);
  ASSERT_TRUE(library.converged());
  ASSERT_EQ(j["eigenvalues"].size(), library.eigenvalues.size());
  for (std::size_t k = 0; k < library.eigenvalues.size(); ++k) {
    const double scale = std::abs(library.eigenvalues[k]);
    EXPECT_NEAR(j["eigenvalues"][k][0].get<double>(), library.eigenvalues[k].real(), 1e-9 * scale) << k;
    EXPECT_NEAR(j["eigenvalues"][k][1].get<double>(), library.eigenvalues[k].imag(), 1e-9 * scale) << k;
    EXPECT_EQ(j["krein"][k], library.krein[k]) << k;
  }
  EXPECT_EQ(j["negative_in_plane"], 1);
  EXPECT_EQ(j["negative_out_of_plane"], 1);
  EXPECT_EQ(j["unstable_count"], library.unstable_count);
  EXPECT_EQ(j["verdict"], verdict_name(library.verdict));
  EXPECT_EQ(j["symmetry_removed"], true);
  EXPECT_FALSE(j.contains("si"));
}

// Mode 1 has no negative stiffness: stable with or without damping (damped, every eigenvalue decays).
TEST(GyroscopicReport, ModeOneIsStable) {
  for (const double damping : {0.0, 0.5}) {
    const GyroscopicReportSettings s = settings_with(damping);
    const nlohmann::ordered_json j = gyroscopic_json(analyze_gyroscopic_point(10.0, 1, s), s);
    EXPECT_EQ(j["verdict"], "stable") << damping;
    EXPECT_EQ(j["unstable_count"], 0) << damping;
    EXPECT_EQ(j["max_real_part"], 0.0) << damping;
    if (damping > 0.0) {
      for (const auto& l : j["eigenvalues"]) EXPECT_LT(l[0].get<double>(), 0.0) << l;
    }
  }
}

// Issue 12: mode 2 flutters at alpha = 20 (a complex quadruple); the frequency is that of the most unstable
// eigenvalue, which is among the listed ones, and it is off the axis (Krein 0).
TEST(GyroscopicReport, ModeTwoFluttersAtAlphaTwenty) {
  const GyroscopicReportSettings s = settings_with();
  const gyroscopic::GyroscopicState p = analyze_gyroscopic_point(20.0, 2, s);
  const nlohmann::ordered_json j = gyroscopic_json(p, s);
  EXPECT_EQ(j["verdict"], "flutter");
  EXPECT_GT(j["max_real_part"].get<double>(), 0.0);
  ASSERT_FALSE(j["flutter_frequency"].is_null());
  EXPECT_EQ(j["unstable_count"], 2);  // one quadruple: two eigenvalues with Re > 0
  bool listed = false;
  for (std::size_t k = 0; k < j["eigenvalues"].size(); ++k) {
    const auto& l = j["eigenvalues"][k];
    if (l[0] == j["max_real_part"] && l[1] == j["flutter_frequency"]) {
      listed = true;
      EXPECT_EQ(j["krein"][k], 0);
    }
  }
  EXPECT_TRUE(listed);
}

// Kelvin-Tait-Chetaev: with D = gamma M the eigenvalues with Re > 0 are as many as the negative stiffness
// directions (mode 3: two in plane, two out of plane), and no warning says otherwise.
TEST(GyroscopicReport, DampingGivesTheNegativeStiffnessCount) {
  const GyroscopicReportSettings s = settings_with(0.2);
  const nlohmann::ordered_json j = gyroscopic_json(analyze_gyroscopic_point(40.7747, 3, s), s);
  EXPECT_EQ(j["negative_in_plane"], 2);
  EXPECT_EQ(j["negative_out_of_plane"], 2);
  EXPECT_EQ(j["unstable_count"], 4);
  EXPECT_NE(j["verdict"], "stable");
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"];
  EXPECT_EQ(j["damping"], 0.2);
}

// SI values only with SI input: rates times sqrt(g/l) in 1/s.
TEST(GyroscopicReport, SiRatesWithSiInput) {
  GyroscopicReportSettings s = settings_with(0.0, true);
  s.scales = {.length = 2.0, .gravity = 9.81};
  const nlohmann::ordered_json j = gyroscopic_json(analyze_gyroscopic_point(20.0, 2, s), s);
  const double unit = std::sqrt(9.81 / 2.0);
  ASSERT_TRUE(j.contains("si"));
  EXPECT_NEAR(j["si"]["omega_rad_s"].get<double>(), std::sqrt(20.0) * unit, 1e-12);
  EXPECT_NEAR(j["si"]["max_real_part_per_s"].get<double>(), j["max_real_part"].get<double>() * unit, 1e-12);
  EXPECT_NEAR(j["si"]["flutter_frequency_rad_s"].get<double>(), j["flutter_frequency"].get<double>() * unit, 1e-12);
  EXPECT_EQ(j["si"]["eigenvalues_per_s"].size(), j["eigenvalues"].size());
}

// The text form: one row per listed eigenvalue under a header, every row's columns ending where the
// header's do (right-aligned numbers), no key = value lines.
TEST(GyroscopicReport, TableIsAligned) {
  const GyroscopicReportSettings s = settings_with();
  const gyroscopic::GyroscopicState p = analyze_gyroscopic_point(20.0, 2, s);
  const std::string table = gyroscopic_table(p, s);
  EXPECT_EQ(table.substr(0, table.find("\nEigenvalues")).find(" = "), std::string::npos);  // no SI: no "x = y 1/s"
  std::istringstream in(table.substr(table.find("\nk ") + 1));
  std::string header;
  std::getline(in, header);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
    EXPECT_EQ(line.size(), header.size()) << line;
  }
  EXPECT_EQ(rows, p.spectrum.eigenvalues.size());
}

// A mode below its branch point is bad input naming alpha_n (exit 2), as in the plane.
TEST(GyroscopicReport, AbsentModeIsInputError) {
  const GyroscopicReportSettings s = settings_with();
  try {
    analyze_gyroscopic_point(5.0, 3, s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_3 = 18.72"), std::string::npos) << e.what();
  }
}

std::vector<std::vector<double>> csv_rows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

// The vertical state's slowest eigenvector is the hanging chain's first mode, a whirl: in the rotating frame
// y and z turn a quarter period apart with equal amplitude, |d(s)| proportional to J0(j01 sqrt(1 - s))
// (GSL), the axial part negligible. Checked on the CSV's nodes to 2e-3 of the largest amplitude.
TEST(GyroscopicReport, EigenvectorCsvIsTheHangingChainMode) {
  GyroscopicReportSettings s = settings_with();
  s.gyroscopic.eigenvectors = true;
  s.gyroscopic.eigenvalues = 3;
  const gyroscopic::GyroscopicState p = analyze_gyroscopic_point(1.0, 0, s);
  const std::string csv = eigenvector_csv(p, s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "k,re_lambda,im_lambda,s,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im");
  const auto rows = csv_rows(csv);
  const std::size_t nodes = static_cast<std::size_t>(p.elements) + 1;
  ASSERT_EQ(rows.size(), nodes * p.spectrum.eigenvalues.size());
  const double j01 = gsl_sf_bessel_zero_J0(1);
  const auto amplitude = [](const std::vector<double>& r, int first) { return std::hypot(r[first], r[first + 3]); };
  const double free_end = std::hypot(amplitude(rows[nodes - 1], 8), amplitude(rows[nodes - 1], 9));
  ASSERT_GT(free_end, 0.0);
  for (std::size_t i = 0; i < nodes; ++i) {
    const auto& r = rows[i];
    EXPECT_EQ(r[0], 1.0);
    EXPECT_NEAR(r[3], static_cast<double>(i) / p.elements, 1e-15);
    EXPECT_NEAR(r[2], std::abs(j01 / 2.0 - 1.0), 1e-3);  // the whirl at |W_1 - omega|
    const double expected = free_end * gsl_sf_bessel_J0(j01 * std::sqrt(1.0 - r[3]));
    EXPECT_NEAR(std::hypot(amplitude(r, 8), amplitude(r, 9)), expected, 2e-3 * free_end) << "s = " << r[3];
    EXPECT_NEAR(amplitude(r, 8), amplitude(r, 9), 2e-3 * free_end) << "s = " << r[3];
    EXPECT_LT(amplitude(r, 7), 2e-3 * free_end) << "s = " << r[3];
  }
}

// A hand-made sweep of mode 2 across one window [19.388, 20.865]: samples at 19, 19.5, 20, 21.
gyroscopic::GyroscopicSweep window_sweep() {
  const auto sample = [](double alpha, gyroscopic::Verdict v) {
    gyroscopic::GyroscopicSample p{alpha, 0.1 * alpha, {}, {}};
    const bool flutter = v == gyroscopic::Verdict::Flutter;
    p.spectrum.verdict = v;
    p.spectrum.growth_rate = flutter ? 0.04 : 0.0;
    p.spectrum.frequency = flutter ? 2.9 : 0.0;
    p.spectrum.eigenvalues = {{-p.spectrum.growth_rate, 2.9}, {p.spectrum.growth_rate, 2.9}, {0.0, 3.6}};
    p.spectrum.krein = flutter ? std::vector<int>{0, 0, 1} : std::vector<int>{-1, 1, 1};
    return p;
  };
  using gyroscopic::Verdict;
  gyroscopic::GyroscopicBranch branch;
  branch.mode = 2;
  branch.samples = {sample(19.0, Verdict::Stable), sample(19.5, Verdict::Flutter), sample(20.0, Verdict::Flutter),
                    sample(21.0, Verdict::Stable)};
  gyroscopic::FlutterWindow w;
  w.mode = 2;
  w.alpha_start = 19.388;
  w.alpha_end = 20.865;
  w.max_growth = 0.0438;
  w.alpha_at_max = 20.0;
  w.frequency = 2.892;
  branch.windows = {w};
  gyroscopic::GyroscopicSweep sweep;
  sweep.branches = {branch};
  return sweep;
}

std::vector<std::vector<std::string>> text_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

// The tables: the windows' header exactly as issue 12 gives it; stability3d.csv with one column count on every
// row (missing eigenvalues empty), the flutter frequency only on flutter rows.
TEST(GyroscopicSweepReport, TablesHaveFixedColumns) {
  const gyroscopic::GyroscopicSweep sweep = window_sweep();
  const auto windows = text_rows(flutter_windows_csv(sweep));
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_EQ(flutter_windows_csv(sweep).substr(0, flutter_windows_csv(sweep).find('\n')),
            "mode,alpha_start,alpha_end,max_growth,alpha_at_max,frequency");
  EXPECT_EQ(windows[1][1], "19.388");
  const auto rows = text_rows(stability3d_csv(sweep));
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), 10u + 2u * kSweepFrequencies);
  EXPECT_EQ(rows[0][9], "im_1");
  EXPECT_EQ(rows[1][3], "stable");
  EXPECT_EQ(rows[1][5], "");
  EXPECT_EQ(rows[2][5], "2.9");
  EXPECT_EQ(rows[2][13], "3.6");  // the third eigenvalue's imaginary part and Krein sign
  EXPECT_EQ(rows[2][14], "1");
  EXPECT_EQ(rows[2][15], "");     // no fourth eigenvalue listed
  EXPECT_EQ(rows[0].back(), "flags");
}

// A sample's flags in stability3d.csv, ';'-separated in the order of its warnings, and report.md's table of
// the flagged states per branch and flag (none: no table).
TEST(GyroscopicSweepReport, FlagsNameEachWarningAndTheReportCountsThem) {
  using gyroscopic::StateWarning;
  gyroscopic::GyroscopicSweep sweep = window_sweep();
  EXPECT_EQ(spatial_report(sweep, {}, false).find("Flagged states"), std::string::npos);
  auto& samples = sweep.branches[0].samples;
  samples[0].warnings = {StateWarning::FrequencyPairReversed};
  samples[1].warnings = {StateWarning::OutOfPlaneCountMismatch, StateWarning::FrequencyPairReversed};
  samples[2].warnings = {StateWarning::InPlaneCountMismatch, StateWarning::PlanarLocking};
  const auto rows = text_rows(stability3d_csv(sweep));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1].back(), "frequency_pair_order");
  EXPECT_EQ(rows[2].back(), "out_of_plane_count;frequency_pair_order");
  EXPECT_EQ(rows[3].back(), "in_plane_count;locking");
  EXPECT_EQ(rows[4].back(), "");
  const std::string report = spatial_report(sweep, {}, false);
  EXPECT_NE(report.find("| mode 2 | `frequency_pair_order` | 2 of 4 | the discretization reverses a pair"), std::string::npos);
  EXPECT_NE(report.find("| mode 2 | `out_of_plane_count` | 1 of 4 |"), std::string::npos);
  EXPECT_NE(report.find("| mode 2 | `locking` | 1 of 4 |"), std::string::npos);
}

// The diagram changes style exactly at the window edges: a stable run to 19.388, a flutter run from there to
// 20.865, a stable run after, each sharing its end points; the edges are marked at interpolated y_free.
TEST(GyroscopicSweepReport, DiagramRunsSwitchAtTheWindowEdges) {
  const output::Figure f = spatial_diagram_figure(window_sweep(), {});
  ASSERT_EQ(f.data.size(), 2u);
  std::vector<std::vector<std::string>> blocks;
  std::istringstream in(f.data[0].content);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> block;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (!block.empty()) blocks.push_back(block);
      block.clear();
    } else {
      block.push_back(line);
    }
  }
  const std::vector<std::vector<std::string>> expected = {
      {"2,19,1.9,0", "2,19.388,1.9388,0"},
      {"2,19.388,1.9388,1", "2,19.5,1.95,1", "2,20,2,1", "2,20.865,2.0865,1"},
      {"2,20.865,2.0865,0", "2,21,2.1,0"}};
  EXPECT_EQ(blocks, expected);
  EXPECT_EQ(f.data[1].content, "mode,alpha,y_free\n2,19.388,1.9388\n2,20.865,2.0865\n");
}

// Without rendering: the data and scripts and report.md, which links no PNG; the list of written files is
// exactly what is in the folder.
TEST(GyroscopicSweepReport, WrittenFilesAreListed) {
  const auto dir = test::fresh_dir("gyroscopic-sweep");
  output::set_rendering(false);
  const std::vector<std::string> written = write_spatial_outputs(dir, window_sweep(), {});
  output::set_rendering(true);
  std::vector<std::string> sorted = written;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, test::names(dir));
  EXPECT_EQ(test::read(dir / "report.md").find(".png"), std::string::npos);
  EXPECT_NE(test::read(dir / "report.md").find("| 2 | 19.388 | 20.865 |"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace helicoseir::report
