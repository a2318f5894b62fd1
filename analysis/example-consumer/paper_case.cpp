// The paper's second form (omega = 12 rad/s, l = 1 m) from C++: critical value, then the equilibrium.
#include <cstdio>

#include "linear/BesselLinearization.hpp"
#include "shooting/ShootingSolver.hpp"

int main() {
  using namespace helicoseir;
  const PhysicalScales scales{1.0, 9.81};
  const double alpha = scales.alpha_from_omega(12.0);
  const shooting::Equilibrium e = shooting::ShootingSolver().solve(alpha, 2);
  std::printf("alpha_2 = %.15g\nalpha = %.15g mode %d: y_free = %.15g, phi_top = %.15g deg\n",
              linear::critical_alpha(2), alpha, e.mode, e.y_free, e.phi_top_deg);
  return e.mode == 2 ? 0 : 1;
}
