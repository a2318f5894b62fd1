#include <gtest/gtest.h>

#include "report/PaperCases.hpp"

namespace helicoseir::report {
namespace {

TEST(PaperCases, TheChainOfSectionFour) {
  EXPECT_DOUBLE_EQ(kPaperChain.density, 0.0785);
  EXPECT_DOUBLE_EQ(kPaperChain.axial_stiffness, 1e5);
  EXPECT_NEAR(kPaperChain.axial_stiffness / (kPaperChain.density * kPaperChain.gravity * kPaperChain.length),
              1.3e5, 0.01e5);
  EXPECT_EQ(kPaperCases[0].mode, 2);
  EXPECT_EQ(kPaperCases[1].mode, 3);
}

}  // namespace
}  // namespace helicoseir::report
