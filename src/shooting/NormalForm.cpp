#include "shooting/NormalForm.hpp"

#include <cmath>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>
#include <memory>
#include <string>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/OnsetFormulation.hpp"

namespace helicoseir::shooting {

namespace {

// integral_0^1 z u(z)^4 dz with u = 2 J1(x) / x, x = 2 sqrt(alpha z): in x, z dz = x^3 dx / (8 alpha^2).
double quartic_moment(double alpha) {
  struct Integrand {
    static double f(double x, void*) {
      const double u = x < 1e-8 ? 1.0 - x * x / 8.0 : 2.0 * gsl_sf_bessel_J1(x) / x;
      return x * x * x * u * u * u * u;
    }
  };
  const std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> workspace(
      gsl_integration_workspace_alloc(2000), &gsl_integration_workspace_free);
  gsl_function f{&Integrand::f, nullptr};
  double value = 0.0, error = 0.0;
  gsl_error_handler_t* previous = gsl_set_error_handler_off();
  const int status = gsl_integration_qag(&f, 0.0, 2.0 * std::sqrt(alpha), 0.0, 1e-13, 2000, GSL_INTEG_GAUSS61,
                                         workspace.get(), &value, &error);
  gsl_set_error_handler(previous);
  if (status != GSL_SUCCESS && !(error <= 1e-11 * std::abs(value))) {
    throw ConvergenceError("the quadrature of the pitchfork coefficient did not converge at alpha = " +
                           std::to_string(alpha) + " (" + gsl_strerror(status) + ")");
  }
  return value / (8.0 * alpha * alpha);
}

}  // namespace

PitchforkCoefficients leading_pitchfork_coefficients(int n) {
  const double j = linear::bessel_zero_j0(n);
  const double alpha = linear::critical_alpha(n);
  const double j1 = gsl_sf_bessel_J1(j);
  PitchforkCoefficients c;
  c.mode = n;
  c.nonlinear_part = 0.5 * alpha * quartic_moment(alpha) / (2.0 * j1 / j);
  c.a2 = c.nonlinear_part * std::sqrt(alpha) / j1;
  c.onset_coefficient = 1.0 / (alpha * std::sqrt(c.a2));
  return c;
}

PitchforkCoefficients pitchfork_coefficients(int n) {
  PitchforkCoefficients c = leading_pitchfork_coefficients(n);
  const double j = linear::bessel_zero_j0(n);
  const double alpha = linear::critical_alpha(n);
  const double j1 = gsl_sf_bessel_J1(j);
  // Second order: J0(2 sqrt(alpha)) + s H(s, alpha) = 0 with s = tau_free^2 = s1 delta + s2 delta^2,
  // delta = alpha - alpha_n; J0 contributes -J1 j delta / (2 alpha_n) + J1 j delta^2 / (4 alpha_n^2).
  constexpr double kTolerance = 1e-13;
  const double h_s = 1e-4, h_alpha = 1e-4;  // truncation O(h^2) of about 1e-9, rounding 1e-13 / h
  const double dh_ds = (onset_nonlinear_part(alpha, h_s, kTolerance) - onset_nonlinear_part(alpha, -h_s, kTolerance)) /
                       (2.0 * h_s);
  const double dh_dalpha = (onset_nonlinear_part(alpha + h_alpha, 0.0, kTolerance) -
                            onset_nonlinear_part(alpha - h_alpha, 0.0, kTolerance)) / (2.0 * h_alpha);
  const double h0 = c.nonlinear_part;
  const double s1 = j1 * j / (2.0 * alpha * h0);
  const double s2 = -(j1 * j / (4.0 * alpha * alpha) + dh_ds * s1 * s1 + dh_dalpha * s1) / h0;
  // y_free = sqrt(s) / alpha: the square root and the 1 / alpha each add a first-order term.
  c.onset_correction = s2 / (2.0 * s1) - 1.0 / alpha;
  return c;
}

}  // namespace helicoseir::shooting
