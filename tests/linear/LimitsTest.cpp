// The tool's limits agree with the linear theory they come from: kMaxMode is the number of modes born
// below kMaxAlpha (alpha_63 = 9716 <= 1e4 < alpha_64 = 10028).
#include <gtest/gtest.h>

#include "common/Limits.hpp"
#include "linear/BesselLinearization.hpp"

namespace helicoseir {
namespace {

TEST(Limits, TheLargestModeIsTheLastOneBornBelowTheLargestAlpha) {
  EXPECT_EQ(linear::modes_below(kMaxAlpha), kMaxMode);
  EXPECT_LE(linear::critical_alpha(kMaxMode), kMaxAlpha);
  EXPECT_GT(linear::critical_alpha(kMaxMode + 1), kMaxAlpha);
}

}  // namespace
}  // namespace helicoseir
