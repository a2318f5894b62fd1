#include <gtest/gtest.h>

#include <cmath>

#include "common/Format.hpp"

namespace helicoseir {
namespace {

TEST(Format, FifteenSignificantDigits) {
  EXPECT_EQ(format_number(M_PI), "3.14159265358979");
  EXPECT_EQ(format_number(-1.0 / 3.0 * 1e-20), "-3.33333333333333e-21");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_DOUBLE_EQ(round_significant(M_PI), 3.14159265358979);
}

}  // namespace
}  // namespace helicoseir
