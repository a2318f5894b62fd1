// The comparison data parser: valid files, each kind of malformed row (with the line in the message),
// and a randomized campaign of mutated and random inputs that must end in a value or a clean InputError.
#include <gtest/gtest.h>

#include <random>

#include "common/Errors.hpp"
#include "compare/DataFile.hpp"
#include "common/DecimalText.hpp"

namespace helicoseir::compare {
namespace {

const std::string kValid =
    "# comment\n"
    "source,mode,alpha,quantity,value,uncertainty\n"
    "\n"
    "\"Smith, 2001 \"\"Fig. 2\"\"\",2,14.7,y_free,0.25,0.01\n"
    "exact,1,,alpha_critical,1.4457964907367,\n"
    "x,3,40.8,phi_top_deg,-12.5,\r\n";

TEST(DataFile, ParsesQuotedFieldsOptionalColumnsAndComments) {
  const auto points = parse_data(kValid, "d.csv");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].line, 4);
  EXPECT_EQ(points[0].source, "Smith, 2001 \"Fig. 2\"");
  EXPECT_EQ(points[0].mode, 2);
  EXPECT_EQ(*points[0].alpha, 14.7);
  EXPECT_EQ(points[0].quantity, Quantity::YFree);
  EXPECT_EQ(points[0].value, 0.25);
  EXPECT_EQ(*points[0].uncertainty, 0.01);
  EXPECT_FALSE(points[1].alpha);
  EXPECT_EQ(points[1].quantity, Quantity::AlphaCritical);
  EXPECT_FALSE(points[1].uncertainty);
  EXPECT_EQ(points[2].quantity, Quantity::PhiTopDeg);
  EXPECT_EQ(points[2].value, -12.5);
  EXPECT_EQ(points[2].line, 6);
}

TEST(DataFile, HeaderWithoutUncertaintyColumn) {
  const auto points = parse_data("source,mode,alpha,quantity,value\nA,1,2,t_top,0.6\n", "d.csv");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].quantity, Quantity::TTop);
}

void expect_error(const std::string& row, const std::string& fragment) {
  const std::string text = "source,mode,alpha,quantity,value,uncertainty\n" + row + "\n";
  try {
    parse_data(text, "d.csv");
    ADD_FAILURE() << "accepted: " << row;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("d.csv line 2: "), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(DataFile, MalformedRowsNameTheLineAndTheField) {
  expect_error("A,0,2,y_free,0.5,", "mode '0'");
  expect_error("A,64,2,y_free,0.5,", "mode '64' must be an integer from 1 to 63");
  expect_error("A,1.5,2,y_free,0.5,", "mode '1.5'");
  expect_error("A,1,-2,y_free,0.5,", "alpha '-2'");
  expect_error("A,1,2e5,y_free,0.5,", "alpha '2e5'");
  expect_error("A,1,,y_free,0.5,", "alpha ''");
  expect_error("A,1,2,alpha_critical,0.5,", "alpha must be empty");
  expect_error("A,1,2,radius,0.5,", "quantity 'radius'");
  expect_error("A,1,2,y_free,nan,", "value 'nan'");
  expect_error("A,1,2,y_free,1e999,", "value '1e999'");
  expect_error("A,1,2,y_free, 0.5,", "value ' 0.5'");
  expect_error("A,1,2,y_free,0.5,0", "uncertainty '0'");
  expect_error("A,1,2,y_free,0.5,-1", "uncertainty '-1'");
  expect_error("A,1,2,y_free,0.5", "5 fields");
  expect_error("A,1,2,y_free,0.5,1,7", "7 fields");
  expect_error(",1,2,y_free,0.5,", "source is empty");
  expect_error("\"A,1,2,y_free,0.5,", "not closed");
  expect_error("\"A\"x,1,2,y_free,0.5,", "quoted field must be followed");
  expect_error("A\"B,1,2,y_free,0.5,", "quote inside an unquoted field");
}

// A data file's modes are the diagram's: 1 to kMaxMode = 63, the modes born below alpha = 1e4 (rows of
// modes 61 to 63 were refused while the data file had its own limit of 60).
TEST(DataFile, ModesUpToTheLastOneBornBelowTheLargestAlpha) {
  const auto points = parse_data("source,mode,alpha,quantity,value\nA,61,,alpha_critical,9100\n"
                                 "A,62,,alpha_critical,9400\nA,63,1e4,y_free,0.01\n", "d.csv");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].mode, 61);
  EXPECT_EQ(points[1].mode, 62);
  EXPECT_EQ(points[2].mode, 63);
}

// The command line's rule (common/DecimalText.hpp) in data files: decimal only, leading zeros decimal,
// no hex, and magnitudes a double cannot hold are out of range.
TEST(DataFile, NumbersFollowTheDecimalRuleOfTheCommandLine) {
  expect_error("A,0x10,2,y_free,0.5,", "mode '0x10'");
  expect_error("A,1,0x10,y_free,0.5,", "alpha '0x10' is not a finite decimal number");
  expect_error("A,1,2,y_free,0x1p-2,", "value '0x1p-2' is not a finite decimal number");
  expect_error("A,1,2,y_free,1e309,", "value '1e309' is out of range for a double");
  expect_error("A,1,2,y_free,1e-320,", "value '1e-320' is out of range for a double");
  expect_error("A,1,2,y_free,0.5,1e-320", "uncertainty '1e-320' is out of range");
  expect_error("A,1,2,y_free,+-1,", "value '+-1'");
  expect_error("A,1 ,2,y_free,0.5,", "mode '1 '");
  const auto points = parse_data("source,mode,alpha,quantity,value\nA,010,+20.5,y_free,-0\n", "d.csv");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].mode, 10);
  EXPECT_EQ(*points[0].alpha, 20.5);
  EXPECT_EQ(points[0].value, 0.0);
}

TEST(DataFile, WhitespaceOnlyLinesAreBlank) {
  const auto points = parse_data("  \nsource,mode,alpha,quantity,value\n \t \r\nA,1,2,t_top,0.6\n\t\n", "d.csv");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].line, 4);
}

// The rule itself, on the values that other parsers read differently (strtol base 0: 010 is 8, 0x10 is
// 16; strtod: 0x10 is 16, " 5" is 5, 1e309 is inf, 1e-320 a subnormal).
TEST(DecimalText, OneRuleForIntegersAndRealNumbers) {
  long long i = -1;
  EXPECT_EQ(parse_decimal("010", i), ParsedNumber::Ok);
  EXPECT_EQ(i, 10);
  EXPECT_EQ(parse_decimal("+5", i), ParsedNumber::Ok);
  EXPECT_EQ(i, 5);
  EXPECT_EQ(parse_decimal("-0", i), ParsedNumber::Ok);
  EXPECT_EQ(i, 0);
  for (const char* bad : {"", " ", " 5", "5 ", "0x10", "1e3", "12abc", "1.5", "+", "+-5", "++5", "-"}) {
    EXPECT_EQ(parse_decimal(bad, i), ParsedNumber::NotANumber) << "'" << bad << "'";
  }
  EXPECT_EQ(parse_decimal("99999999999999999999", i), ParsedNumber::OutOfRange);
  int small = 0;
  EXPECT_EQ(parse_decimal("3000000000", small), ParsedNumber::OutOfRange);
  double d = -1;
  EXPECT_EQ(parse_decimal("010", d), ParsedNumber::Ok);
  EXPECT_EQ(d, 10.0);
  EXPECT_EQ(parse_decimal("+2.5e-3", d), ParsedNumber::Ok);
  EXPECT_EQ(d, 0.0025);
  EXPECT_EQ(parse_decimal("2.2250738585072014e-308", d), ParsedNumber::Ok);  // the smallest normal double
  EXPECT_EQ(parse_decimal("0e-999", d), ParsedNumber::Ok);
  EXPECT_EQ(d, 0.0);
  for (const char* bad : {"", " ", " 5", "0x10", "0x1p3", "inf", "-inf", "nan", "infinity", "1e", "12abc", "1,5"}) {
    EXPECT_EQ(parse_decimal(bad, d), ParsedNumber::NotANumber) << "'" << bad << "'";
  }
  for (const char* big_or_tiny : {"1e309", "-1e309", "1e-320", "-1e-320", "1e-400", "2e-308"}) {
    EXPECT_EQ(parse_decimal(big_or_tiny, d), ParsedNumber::OutOfRange) << big_or_tiny;
  }
}

TEST(DataFile, HeaderAndEmptyFiles) {
  EXPECT_THROW(parse_data("", "d.csv"), InputError);
  EXPECT_THROW(parse_data("# only a comment\n", "d.csv"), InputError);
  EXPECT_THROW(parse_data("source,mode,alpha,quantity,value\n", "d.csv"), InputError);
  try {
    parse_data("\nmode,source,alpha,quantity,value\n", "d.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d.csv line 2: the header"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_data_file("/nonexistent/helicoseir/data.csv"), InputError);
}

// Random edits of a valid file (and random byte strings): parsing must return or throw InputError whose
// message names the file and a line; never crash, hang or throw anything else (ASan/UBSan check the rest).
TEST(DataFile, RandomizedMalformedInputsFailCleanly) {
  std::mt19937 rng(20240611);
  static constexpr char kAlphabet[] = ",\"\n\r#0123456789.eE+-_ abcdefghijklmnopqrstuvwxyz\xEF\xBB\xBF\0\xff";
  const std::string alphabet(kAlphabet, sizeof kAlphabet - 1);  // with the NUL byte
  const auto pick = [&](const std::string& s) { return s[std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng)]; };
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text = kValid;
    if (trial % 10 == 0) {
      text.clear();
      const int length = std::uniform_int_distribution<int>(0, 200)(rng);
      for (int i = 0; i < length; ++i) text += pick(alphabet);
    } else {
      const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
        switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
          case 0: text.erase(at, 1); break;
          case 1: text.insert(at, 1, pick(alphabet)); break;
          case 2: text[at] = pick(alphabet); break;
          default: text.insert(at, text.substr(at, 30)); break;
        }
      }
    }
    try {
      const auto points = parse_data(text, "fuzz.csv");
      ++accepted;
      for (const auto& p : points) {
        EXPECT_GE(p.mode, 1);
        EXPECT_TRUE(std::isfinite(p.value));
        EXPECT_EQ(p.alpha.has_value(), p.quantity != Quantity::AlphaCritical);
      }
    } catch (const InputError& e) {
      ++rejected;
      const std::string what = e.what();
      ASSERT_EQ(what.rfind("fuzz.csv", 0), 0u) << what;
      ASSERT_LT(what.size(), 400u) << what;
    }
  }
  // The campaign exercised both outcomes.
  EXPECT_GT(accepted, 100);
  EXPECT_GT(rejected, 1000);
}

}  // namespace
}  // namespace helicoseir::compare
