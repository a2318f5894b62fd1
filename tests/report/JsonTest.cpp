// JSON output: every number with the 15 significant digits of the CSVs, strings untouched.
#include "report/Json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "common/Format.hpp"

namespace helicoseir::report {
namespace {

// 2.404825557695773 (j0,1) rounded to 15 digits is a double that nlohmann writes with 17.
TEST(Json, NumbersHaveTheFifteenDigitsOfTheCsvs) {
  nlohmann::ordered_json j;
  j["j0"] = std::strtod("2.40482555769577", nullptr);
  j["third"] = 1.0 / 3.0;
  j["tiny"] = -1.25e-300;
  j["whole"] = 1e6;
  j["count"] = 42;
  j["list"] = {0.1 + 0.2, -7.5};
  const std::string text = dump(j);
  EXPECT_NE(text.find("\"j0\": 2.40482555769577,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"third\": " + format_number(1.0 / 3.0) + ","), std::string::npos) << text;
  EXPECT_NE(text.find("\"tiny\": -1.25e-300,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"whole\": 1000000,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"count\": 42,"), std::string::npos) << text;
  EXPECT_NE(text.find("0.3,"), std::string::npos) << text;
  EXPECT_NE(text.find("-7.5"), std::string::npos) << text;
  // Read back, each value is within half a unit of the 15th digit of the original.
  const auto back = nlohmann::json::parse(text);
  EXPECT_NEAR(back["third"].get<double>(), 1.0 / 3.0, 5e-16);
  EXPECT_EQ(back["count"].get<int>(), 42);
}

TEST(Json, DigitsInsideStringsAreNotNumbers) {
  nlohmann::ordered_json j;
  j["warning"] = "alpha 2.4048255576957702 and \"quoted 0.30000000000000004\" stay as written";
  j["value"] = 0.1 + 0.2;
  const std::string text = dump(j);
  EXPECT_NE(text.find("alpha 2.4048255576957702 and \\\"quoted 0.30000000000000004\\\" stay"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\"value\": 0.3\n"), std::string::npos) << text;
}

// The text form (solve and stability without --json): two aligned columns, the JSON's keys with dots for
// nested objects, the same digits as the JSON, each subchain in a row of its own.
TEST(Json, TextTableHasTheKeysAlignedAndTheJsonsDigits) {
  nlohmann::ordered_json j;
  j["alpha"] = std::strtod("2.40482555769577", nullptr);
  j["newton_iterations"] = 7;
  j["eigenvalues"] = {0.1 + 0.2, -7.5};
  j["warnings"] = nlohmann::ordered_json::array();
  j["si"]["omega_rad_s"] = 12.0;
  j["subchains"] = {{{"node", 0.5}, {"mode", 1}}, {{"node", 0.75}, {"mode", 2}}};
  const std::string expected =
      "alpha              2.40482555769577\n"
      "newton_iterations  7\n"
      "eigenvalues        0.3, -7.5\n"
      "warnings           none\n"
      "si.omega_rad_s     12\n"
      "subchains[1]       node 0.5, mode 1\n"
      "subchains[2]       node 0.75, mode 2\n";
  EXPECT_EQ(text_table(j), expected);
}

}  // namespace
}  // namespace helicoseir::report
