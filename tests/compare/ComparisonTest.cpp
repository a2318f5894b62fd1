// Comparison against values known independently of the continuation: the Bessel critical values of the
// shipped example file and the shooting solver's bracketing scan at fixed alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "common/Errors.hpp"
#include "compare/Comparison.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::compare {
namespace {

// The exact rows (the Bessel critical values) match to round-off; each synthetic row is the model's y_free
// times the (1 + e) its source states, rounded to 4 digits, so its relative residual is e to that rounding.
TEST(Comparison, ShippedExampleMatchesTheBesselCriticalValuesAndItsStatedNoise) {
  const auto data = read_data_file(std::filesystem::path(HELICOSEIR_SOURCE_DIR) / "analysis/data/example-comparison.csv");
  ASSERT_EQ(data.size(), 14u);
  const Comparison c = compare(data, "example.csv");
  int synthetic = 0;
  for (const Residual& r : c.residuals) {
    ASSERT_TRUE(r.relative);
    if (r.data.quantity == Quantity::AlphaCritical) {
      EXPECT_LT(std::abs(*r.relative), 1e-10) << "line " << r.data.line;
      continue;
    }
    const std::size_t at = r.data.source.find("(1 ");
    ASSERT_NE(at, std::string::npos) << "line " << r.data.line << " states no noise: " << r.data.source;
    const double e = std::stod(r.data.source.substr(at + 3));
    EXPECT_NEAR(*r.relative, e, 1e-3) << "line " << r.data.line;
    ++synthetic;
  }
  EXPECT_EQ(synthetic, 9);
}

// Data placed at known distances from critical values computed here from the zeros of J0 as printed in
// Abramowitz & Stegun, Table 9.5: the residuals, relative residuals and residuals in units of the
// uncertainty are then known without the comparison's own arithmetic.
TEST(Comparison, ResidualsOfDataAtKnownOffsetsFromTheTabulatedCriticalValues) {
  struct Row {
    int mode;
    double j0;  // A&S Table 9.5
    double offset;
    double uncertainty;
  };
  const Row rows[] = {{1, 2.404825557695773, 0.01, 0.005}, {2, 5.520078110286311, -0.5, 0.25},
                      {3, 8.653727912911012, 0.125, 1.0}};
  std::ostringstream text;
  text.precision(17);
  text << "source,mode,alpha,quantity,value,uncertainty\n";
  for (const Row& r : rows) {
    text << "A&S," << r.mode << ",,alpha_critical," << r.j0 * r.j0 / 4 + r.offset << ',' << r.uncertainty << '\n';
  }
  const Comparison c = compare(parse_data(text.str(), "offsets.csv"), "offsets.csv");
  ASSERT_EQ(c.residuals.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Row& r = rows[i];
    const double alpha_n = r.j0 * r.j0 / 4;
    EXPECT_NEAR(c.residuals[i].model, alpha_n, 1e-12 * alpha_n) << "mode " << r.mode;
    EXPECT_NEAR(c.residuals[i].residual, r.offset, 1e-11) << "mode " << r.mode;
    EXPECT_NEAR(*c.residuals[i].relative, r.offset / alpha_n, 1e-11) << "mode " << r.mode;
    EXPECT_NEAR(*c.residuals[i].in_uncertainty, r.offset / r.uncertainty, 1e-10) << "mode " << r.mode;
  }
}

TEST(Comparison, ModelValuesAreTheShootingSolutionsAtTheDataAlpha) {
  const shooting::ShootingSolver solver;
  const shooting::Equilibrium e2 = solver.solve(14.7, 2, 2);
  const shooting::Equilibrium e3 = solver.solve(40.8, 3, 2);
  std::ostringstream text;
  text.precision(17);
  text << "source,mode,alpha,quantity,value,uncertainty\n"
       << "test,2,14.7,y_free," << e2.y_free + 0.02 << ",0.01\n"
       << "test,3,40.8,phi_top_deg,30,\n"
       << "test,3,40.8,x_free,0.7,0.1\n";
  const Comparison c = compare(parse_data(text.str(), "t.csv"), "t.csv");
  ASSERT_EQ(c.residuals.size(), 3u);
  EXPECT_LT(std::abs(c.residuals[0].model / e2.y_free - 1.0), 1e-10);
  EXPECT_LT(std::abs(c.residuals[1].model / e3.phi_top_deg - 1.0), 1e-10);
  EXPECT_LT(std::abs(c.residuals[2].model / e3.x_free - 1.0), 1e-10);
  EXPECT_NEAR(*c.residuals[0].in_uncertainty, 2.0, 1e-8);  // the row lies 0.02 = 2 uncertainties above
  EXPECT_FALSE(c.residuals[1].in_uncertainty);
  const std::string csv = residuals_csv(c.residuals);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "line,source,mode,alpha,quantity,value,uncertainty,model,residual,relative_residual,"
            "residual_in_uncertainty");
}

TEST(Comparison, ModeThatDoesNotExistAtTheAlphaIsAnInputErrorNamingTheFileAndTheLine) {
  const std::string text = "source,mode,alpha,quantity,value\ntest,1,2,y_free,0.7\ntest,3,10,y_free,0.1\n";
  try {
    compare(parse_data(text, "t.csv"), "t.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv line 3: mode 3 does not exist at alpha = 10"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace helicoseir::compare
