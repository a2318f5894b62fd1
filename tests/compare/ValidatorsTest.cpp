// The command line reads numbers by the data files' decimal rule, and an option receives exactly the value
// its validator checked: CLI11 converts the text itself after the validators (strtoll with base 0 reads
// "010" as octal 8, strtold reads "0x10" as 16), so the validators hand it a canonical spelling. Here, next
// to the data file tests, because this test binary is the one that links CLI11 and the command sources.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "cli/Validators.hpp"

namespace helicoseir::cli {
namespace {

template <class Number>
Number parsed(const CLI::Validator& validator, const std::string& text) {
  CLI::App app;
  Number value{};
  app.add_option("--x", value)->transform(validator);
  const char* argv[] = {"test", "--x", text.c_str()};
  app.parse(3, argv);
  return value;
}

std::string rejection(const CLI::Validator& validator, const std::string& text) {
  try {
    parsed<double>(validator, text);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Validators, IntegersAreDecimal) {
  const CLI::Validator v = integer_in(-100, 100);
  EXPECT_EQ(parsed<int>(v, "010"), 10);
  EXPECT_EQ(parsed<int>(v, "0099"), 99);
  EXPECT_EQ(parsed<int>(v, "+7"), 7);
  EXPECT_EQ(parsed<int>(v, "-0"), 0);
  EXPECT_EQ(parsed<int>(v, "-010"), -10);
  EXPECT_EQ(rejection(v, "0x10"), "--x: '0x10' is not an integer in decimal notation; valid: an integer from -100 to 100");
  EXPECT_EQ(rejection(v, "101"), "--x: 101 is out of range; valid: an integer from -100 to 100");
}

// Random doubles over the whole normal range, spelled with 17 significant digits (each spelling names one
// double exactly): the option must hold that very double, bit for bit.
TEST(Validators, RealNumbersArriveBitForBit) {
  std::mt19937_64 rng(20261215);
  std::uniform_int_distribution<std::uint64_t> bits(0x0010000000000000ull, 0x7fefffffffffffffull);  // normal, > 0
  const CLI::Validator v = number_above(0.0, "> 0");
  for (int i = 0; i < 5000; ++i) {
    const double expected = std::bit_cast<double>(bits(rng));
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", expected);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parsed<double>(v, text)), std::bit_cast<std::uint64_t>(expected)) << text;
  }
  EXPECT_EQ(parsed<double>(v, "010.5"), 10.5);
  EXPECT_EQ(parsed<double>(v, "+2.5e-3"), 0.0025);
}

TEST(Validators, RejectionsNameTheValueAndTheRange) {
  const CLI::Validator v = number_in(0.0, 1e4, "0 < alpha <= 1e4");
  EXPECT_EQ(rejection(v, "0x10"), "--x: '0x10' is not a number in decimal notation; valid: 0 < alpha <= 1e4");
  EXPECT_EQ(rejection(v, " 5"), "--x: ' 5' is not a number in decimal notation; valid: 0 < alpha <= 1e4");
  EXPECT_EQ(rejection(v, "2e4"), "--x: 2e4 is out of range; valid: 0 < alpha <= 1e4");
  for (const char* tiny_or_huge : {"1e-320", "1e309"}) {
    EXPECT_EQ(rejection(v, tiny_or_huge), std::string("--x: ") + tiny_or_huge +
                                              " is out of range for a double (magnitudes 2.2e-308 to 1.8e308, or 0); "
                                              "valid: 0 < alpha <= 1e4");
  }
}

TEST(Validators, ModeRanges) {
  const CLI::Validator v = mode_range(1, 60);
  EXPECT_EQ(v("010-012"), "");
  EXPECT_EQ(v("7"), "");
  EXPECT_EQ(v("0-3"), "0-3 is out of range; valid: N or N-M with 1 <= N <= M <= 60");
  EXPECT_EQ(v("3-1"), "'3-1' is not a range of modes; valid: N or N-M with 1 <= N <= M <= 60");
  for (const char* bad : {"", "-", "1-", "-3", "0x1", "1-0x3", " 1", "1 -2", "1e1"}) {
    EXPECT_NE(v(bad), "") << "'" << bad << "'";
  }
  const auto range = detail::parse_integer_range("08-09");
  ASSERT_TRUE(range);
  EXPECT_EQ(range->first, 8);
  EXPECT_EQ(range->second, 9);
}

}  // namespace
}  // namespace helicoseir::cli
