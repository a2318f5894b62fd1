#pragma once
// Just above a branch point alpha_n the direct top residual R / tau0 is a small difference of O(1)
// numbers: its Runge-Kutta error (about 1e-13) over its size (about alpha - alpha_n) is the relative error
// of tau0^2, so 1e-9 above alpha_n the amplitude would be wrong by percents. Writing
//   tau = tau0 (u + s w),   s = tau0^2,   u(z) = 2 J1(x) / x,  x = 2 sqrt(alpha z)  (the exact linear solution),
// the configuration equation z tau'' + 2 tau' + alpha tau / sqrt(1 + tau^2) = 0 becomes
//   z w'' + 2 w' + alpha w = alpha v^3 / (c (1 + c)),   v = u + s w,  c = sqrt(1 + s v^2),
// bounded at the free end with w(0) = 0, and the top condition becomes
//   R / tau0 = J0(2 sqrt(alpha)) + s H(s),   H(s) = (w + w')(z = 1).
// The linear part is exact (GSL) and the nonlinear part carries no cancellation, so the root s is as
// accurate as J0(2 sqrt(alpha)) itself, which is limited only by the rounding of alpha.

namespace helicoseir::shooting {

// H(s) at one alpha, integrated with Runge-Kutta-Fehlberg 7(8) to `relative_tolerance`.
double onset_nonlinear_part(double alpha, double s, double relative_tolerance);

struct OnsetRoot {
  double tau0 = 0.0;            // free-end slope of the branch nearest the vertical state at alpha
  double relative_error = 0.0;  // bound on the relative error of tau0, and so of y_free = tau0 / alpha
  int iterations = 0;           // TOMS 748 iterations of the bracketed root
};

// The smallest positive root s of J0(2 sqrt(alpha)) + s H(s), i.e. the branch born at the alpha_n just
// below alpha. Throws ConvergenceError when no sign change is found (alpha too far from a branch point).
OnsetRoot onset_root(double alpha, double relative_tolerance);

}  // namespace helicoseir::shooting
