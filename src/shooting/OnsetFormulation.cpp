#include "shooting/OnsetFormulation.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <boost/math/tools/toms748_solve.hpp>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/Odeint.hpp"

namespace helicoseir::shooting {
namespace odeint = boost::numeric::odeint;

namespace {

using State = std::array<double, 2>;  // w, w'

// v^3 / (c (1 + c)) with c = sqrt(1 + s v^2): (v - f(tau0 v) / tau0) / s without the cancellation.
double cubic_source(double v, double s) {
  const double c = std::sqrt(1.0 + s * v * v);
  return v * v * v / (c * (1.0 + c));
}

struct NonlinearPartEquation {
  double alpha;
  double s;
  void operator()(const State& w, State& dwdz, double z) const {
    const double v = linear::linear_slope_ratio(alpha, z) + s * w[0];
    dwdz[0] = w[1];
    dwdz[1] = (alpha * (cubic_source(v, s) - w[0]) - 2.0 * w[1]) / z;
  }
};

// w = w1 z + w2 z^2 near the free end, from z w'' + 2 w' + alpha w = F(z): (k+1)(k+2) w_{k+1} = F_k - alpha w_k.
State free_end_start(double alpha, double s, double z0) {
  const double c = std::sqrt(1.0 + s);
  const double h = c * (1.0 + c);
  const double w1 = 0.5 * alpha / h;
  const double source_slope = 3.0 / h - s * (1.0 + 2.0 * c) / (c * h * h);  // d(cubic_source)/dv at v = 1
  const double v_slope = -0.5 * alpha + s * w1;                                // v'(0) = u'(0) + s w1
  const double w2 = (alpha * source_slope * v_slope - alpha * w1) / 6.0;
  return {w1 * z0 + w2 * z0 * z0, w1 + 2.0 * w2 * z0};
}

}  // namespace

double onset_nonlinear_part(double alpha, double s, double relative_tolerance) {
  // Two series terms leave an error of order (alpha z0)^3 / 72, far below the tolerance at this z0.
  const double z0 = 1e-4 / (1.0 + alpha);
  State w = free_end_start(alpha, s, z0);
  auto stepper = odeint::make_controlled(relative_tolerance, relative_tolerance,
                                         odeint::runge_kutta_fehlberg78<State>());
  odeint::integrate_adaptive(stepper, NonlinearPartEquation{alpha, s}, w, z0, 1.0, z0);
  return w[0] + w[1];
}

OnsetRoot onset_root(double alpha, double relative_tolerance) {
  const linear::ValueWithError linear_part = linear::linear_top_residual(alpha);
  const auto g = [&](double s) { return linear_part.value + s * onset_nonlinear_part(alpha, s, relative_tolerance); };
  // First guess from H(0); then widen until the residual changes sign (the branch is supercritical).
  double hi = -linear_part.value / onset_nonlinear_part(alpha, 0.0, relative_tolerance);
  const double s_max = alpha * alpha;  // tau0 < alpha: the free end below the horizontal
  if (!(hi > 0.0)) {
    std::ostringstream msg;
    msg.precision(15);
    msg << "no branch is born just below alpha = " << alpha << ": the onset residual has no positive root";
    throw ConvergenceError(msg.str());
  }
  double lo = 0.0, g_lo = linear_part.value, g_hi = g(hi);
  while ((g_hi > 0.0) == (g_lo > 0.0)) {
    if (hi >= s_max) {
      std::ostringstream msg;
      msg.precision(15);
      msg << "no branch near the vertical state at alpha = " << alpha << ": the onset residual keeps its sign";
      throw ConvergenceError(msg.str());
    }
    lo = hi;
    g_lo = g_hi;
    hi = std::min(2.0 * hi, s_max);
    g_hi = g(hi);
  }
  std::uintmax_t iterations = 60;
  const auto [a, b] = boost::math::tools::toms748_solve(
      g, lo, hi, g_lo, g_hi, [](double x, double y) { return y - x <= 4e-16 * y; }, iterations);
  const double s = 0.5 * (a + b);
  // d s / s = dJ0 / |J0| + dH / |H|; the Runge-Kutta part is bounded by ten times its tolerance.
  const double relative_error_s = linear_part.error / std::abs(linear_part.value) + 10.0 * relative_tolerance;
  return {std::sqrt(s), 0.5 * relative_error_s + 0.5 * (b - a) / s, static_cast<int>(iterations)};
}

}  // namespace helicoseir::shooting
