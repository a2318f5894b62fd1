#pragma once
// The pitchfork at each branch point alpha_n in closed form (docs/normal-form.md):
//   alpha = alpha_n + a2 tau_free^2 + ...,   y_free = c_n sqrt(alpha - alpha_n) (1 + d_n (alpha - alpha_n) + ...).
// a2 and c_n follow from a Lyapunov-Schmidt reduction with the explicit adjoint (the linear solution u itself):
//   H0 = (alpha_n / 2) integral_0^1 z u^4 dz / u(1),   a2 = H0 sqrt(alpha_n) / J1(j0n),   c_n = 1 / (alpha_n sqrt(a2)),
// one GSL quadrature per mode. d_n needs the second-order terms of the onset residual, dH/ds and dH/dalpha,
// which come from the onset formulation by central differences.

namespace helicoseir::shooting {

struct PitchforkCoefficients {
  int mode = 0;
  double nonlinear_part = 0.0;     // H0: the onset residual's nonlinear coefficient at alpha_n (quadrature)
  double a2 = 0.0;                 // alpha - alpha_n = a2 tau_free^2 + O(tau_free^4)
  double onset_coefficient = 0.0;  // c_n
  double onset_correction = 0.0;   // d_n
};

// Throws InputError for n < 1, ConvergenceError when the quadrature does not reach its tolerance.
PitchforkCoefficients pitchfork_coefficients(int n);
// H0, a2 and c_n only (one quadrature, no second-order terms): what branch switching needs.
PitchforkCoefficients leading_pitchfork_coefficients(int n);

}  // namespace helicoseir::shooting
