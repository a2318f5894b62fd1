// The nodes of y and the self-similar parts below them (shooting/Nodes.hpp). Each node is checked as a
// zero of y on a dense shape from describe(), interpolated independently of the root finder, and each part
// is solved as a helicoseir of its own: its free-end and top slopes must be the chain's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "linear/BesselLinearization.hpp"
#include "shooting/Nodes.hpp"

namespace helicoseir::shooting {
namespace {

constexpr int kDenseSamples = 20001;

// y at s by the cubic Hermite interpolant of the samples around s, with dy/ds = sin(phi): the error is
// h^4 y'''' / 384, about 1e-14 at h = 5e-5 even on the sharply turning high-alpha shapes.
double y_at(const std::vector<ShapeSample>& shape, double s) {
  const double h = shape[1].s - shape[0].s;
  const auto i = std::min(static_cast<std::size_t>(s / h), shape.size() - 2);
  const ShapeSample& a = shape[i];
  const ShapeSample& b = shape[i + 1];
  const double t = (s - a.s) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * a.y + h10 * h * std::sin(a.phi) + h01 * b.y + h11 * h * std::sin(b.phi);
}

struct Worst {
  double y = 0.0;
  double tau_free = 0.0;
  double t_top = 0.0;
};

void check_case(double alpha, int mode, Worst& worst) {
  const ShootingSolver solver;
  const Equilibrium e = solver.solve(alpha, mode);
  const NodeStructure nodes = find_nodes(solver, e);
  ASSERT_EQ(static_cast<int>(nodes.nodes.size()), mode - 1) << "alpha " << alpha << " mode " << mode;
  ASSERT_EQ(nodes.subchains.size(), nodes.nodes.size());
  const Equilibrium dense = solver.describe(e.tau_free, alpha, kDenseSamples);
  for (std::size_t i = 0; i < nodes.nodes.size(); ++i) {
    const Subchain& part = nodes.subchains[i];
    if (i > 0) {
      EXPECT_GT(nodes.nodes[i], nodes.nodes[i - 1]) << "listed from the top";
    }
    EXPECT_EQ(part.node, nodes.nodes[i]);
    EXPECT_EQ(part.mode, mode - 1 - static_cast<int>(i));
    EXPECT_NEAR(part.length, 1.0 - part.node, 1e-15);
    EXPECT_NEAR(part.alpha, alpha * part.length, 1e-13 * alpha);
    const double y = std::abs(y_at(dense.shape, part.node));
    EXPECT_LT(y, 1e-12) << "alpha " << alpha << " mode " << mode << " node " << part.node;
    // The part below the node, solved on its own.
    const Equilibrium sub = solver.solve(part.alpha, part.mode);
    const double d_free = std::abs(sub.tau_free / e.tau_free - 1.0);
    const double d_top = std::abs(sub.t_top - part.t_top) / std::max(1.0, std::abs(part.t_top));
    EXPECT_LT(d_free, 1e-10) << "alpha " << alpha << " mode " << mode << " part mode " << part.mode;
    EXPECT_LT(d_top, 1e-10) << "alpha " << alpha << " mode " << mode << " part mode " << part.mode;
    worst = {std::max(worst.y, y), std::max(worst.tau_free, d_free), std::max(worst.t_top, d_top)};
  }
}

TEST(Nodes, ZerosOfYAndSelfSimilarParts) {
  Worst worst;
  for (const double alpha : {20.0, 40.8, 100.0, 200.0}) {
    for (int mode = 2; mode <= 5; ++mode) {
      if (alpha > linear::critical_alpha(mode)) check_case(alpha, mode, worst);
    }
  }
  std::printf("max |y(node)| = %.3g, max tau_free deviation = %.3g, max t_top deviation = %.3g\n", worst.y,
              worst.tau_free, worst.t_top);
}

TEST(Nodes, ModeOneHasNone) {
  const ShootingSolver solver;
  const NodeStructure nodes = find_nodes(solver, solver.solve(40.8, 1));
  EXPECT_TRUE(nodes.nodes.empty());
  EXPECT_TRUE(nodes.subchains.empty());
}

}  // namespace
}  // namespace helicoseir::shooting
