#pragma once
// An independent reference for near-onset amplitudes: direct shooting of the configuration equation in
// long double (about 1e-19 rounding, so y_free to about 1e-12 down to 1e-6 above alpha_n), written from
// the equation alone, without the library's series or onset formulation.
#include <array>
#include <cmath>

#include "shooting/Odeint.hpp"

namespace helicoseir::testing {

using Real = long double;
using State = std::array<Real, 2>;

// R / tau0 of z tau'' + 2 tau' + alpha tau / sqrt(1 + tau^2) = 0, started from a three-term series at a
// point so close to the free end that the series error (alpha z0)^3 is below long double rounding.
inline Real direct_residual_long_double(Real tau0, Real alpha) {
  const Real z0 = 1e-6L / (1 + alpha);
  const Real q = 1 + tau0 * tau0;
  const Real f = tau0 / std::sqrt(q), df = 1 / (q * std::sqrt(q)), ddf = -3 * tau0 / (q * q * std::sqrt(q));
  const Real a1 = -alpha * f / 2, a2 = -alpha * df * a1 / 6, a3 = -alpha * (df * a2 + ddf * a1 * a1 / 2) / 12;
  State x{tau0 + z0 * (a1 + z0 * (a2 + z0 * a3)), a1 + z0 * (2 * a2 + 3 * z0 * a3)};
  const auto rhs = [alpha](const State& s, State& d, Real z) {
    d[0] = s[1];
    d[1] = -(2 * s[1] + alpha * s[0] / std::sqrt(1 + s[0] * s[0])) / z;
  };
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(odeint::make_controlled(Real(1e-19) * std::abs(tau0), Real(1e-19),
                                                     odeint::runge_kutta_fehlberg78<State, Real>()),
                             rhs, x, z0, Real(1), z0);
  return (x[0] + x[1]) / tau0;
}

// The root nearest `tau0_guess` by the secant method in long double.
inline Real long_double_root(Real alpha, Real tau0_guess) {
  Real a = tau0_guess, b = tau0_guess * (1 + 1e-6L);
  Real ga = direct_residual_long_double(a, alpha), gb = direct_residual_long_double(b, alpha);
  for (int it = 0; it < 40 && std::abs(b - a) > 1e-17L * std::abs(b); ++it) {
    const Real c = b - gb * (b - a) / (gb - ga);
    a = b;
    ga = gb;
    b = c;
    gb = direct_residual_long_double(b, alpha);
  }
  return b;
}

}  // namespace helicoseir::testing
