#include "shooting/Nodes.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/Errors.hpp"

namespace helicoseir::shooting {

namespace {

// alpha * y = tau + z tau' at one free-end coordinate, by an integration that ends exactly there.
double alpha_y(const ShootingSolver& solver, double tau_free, double alpha, double z) {
  const auto [tau, slope] = solver.slopes_at(tau_free, alpha, {z})[0];
  return tau + z * slope;
}

// Brackets of the sign changes of y on the grid z_j = j / cells, j = 1 .. cells - 1: the top z = 1 is a
// zero of y at every equilibrium and is left out.
std::vector<std::pair<double, double>> sign_change_brackets(const ShootingSolver& solver, double tau_free,
                                                            double alpha, int cells) {
  std::vector<double> z;
  for (int j = 1; j < cells; ++j) z.push_back(static_cast<double>(j) / cells);
  const auto states = solver.slopes_at(tau_free, alpha, z);
  std::vector<std::pair<double, double>> brackets;
  for (std::size_t j = 1; j < z.size(); ++j) {
    const double a = states[j - 1][0] + z[j - 1] * states[j - 1][1];
    const double b = states[j][0] + z[j] * states[j][1];
    if ((a > 0.0) != (b > 0.0)) brackets.emplace_back(z[j - 1], z[j]);
  }
  return brackets;
}

// The grid is refined until it sees every node the shot counts: nodes crowd towards the free end as alpha
// grows (z_1 ~ 1.45 / alpha near onset), and two close nodes on one cell would cancel.
std::vector<std::pair<double, double>> all_brackets(const ShootingSolver& solver, double tau_free, double alpha) {
  const int expected = solver.shoot(tau_free, alpha).interior_sign_changes;
  for (int cells = 256; cells <= (1 << 20); cells *= 4) {
    auto brackets = sign_change_brackets(solver, tau_free, alpha, cells);
    if (static_cast<int>(brackets.size()) == expected) return brackets;
  }
  throw ConvergenceError("the nodes of y at alpha = " + std::to_string(alpha) + ", tau_free = " +
                         std::to_string(tau_free) + " could not be separated on a grid of 2^20 cells");
}

double node_from_free_end(const ShootingSolver& solver, double tau_free, double alpha,
                          std::pair<double, double> bracket) {
  const auto g = [&](double z) { return alpha_y(solver, tau_free, alpha, z); };
  std::uintmax_t iterations = 100;
  const auto [a, b] = boost::math::tools::toms748_solve(
      g, bracket.first, bracket.second, [](double x, double y) { return y - x <= 4e-16 * y; }, iterations);
  return 0.5 * (a + b);
}

}  // namespace

NodeStructure find_nodes(const ShootingSolver& solver, double tau_free, double alpha) {
  const auto brackets = all_brackets(solver, tau_free, alpha);
  std::vector<double> z;
  for (const auto& bracket : brackets) z.push_back(node_from_free_end(solver, tau_free, alpha, bracket));
  const auto slopes = solver.slopes_at(tau_free, alpha, z);
  NodeStructure result;
  // z ascending is s descending: walk backwards to list from the top.
  for (std::size_t i = z.size(); i-- > 0;) {
    result.nodes.push_back(1.0 - z[i]);
    result.subchains.push_back({1.0 - z[i], z[i], alpha * z[i], static_cast<int>(i) + 1, slopes[i][0]});
  }
  return result;
}

NodeStructure find_nodes(const ShootingSolver& solver, const Equilibrium& e) {
  return find_nodes(solver, e.tau_free, e.alpha);
}

}  // namespace helicoseir::shooting
