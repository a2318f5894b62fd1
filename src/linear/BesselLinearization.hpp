#pragma once
// Small-amplitude theory of the helicoseir: z tau'' + 2 tau' + alpha tau = 0 (z = 1 - s/l) has the bounded
// solution tau ~ z^(-1/2) J1(2 sqrt(alpha z)), y ~ J0(2 sqrt(alpha z)). The top condition y(top) = 0
// gives the critical values alpha_n = j0n^2 / 4, which are also the hanging chain's natural frequencies.
#include <vector>

#include "common/Scales.hpp"

namespace helicoseir::linear {

// n-th positive zero of J0 (n >= 1).
double bessel_zero_j0(int n);
// Critical frequency parameter alpha_n = j0n^2 / 4 where mode n leaves the vertical state.
double critical_alpha(int n);
// Angular frequency omega_n = (j0n / 2) sqrt(g / l) of the hanging chain's n-th planar mode, rad/s.
double hanging_chain_omega(int n, const PhysicalScales& scales);
// Number of modes that exist at alpha, i.e. the count of alpha_n < alpha.
int modes_below(double alpha);

// The linearized top residual R / tau0 = J0(2 sqrt(alpha)) with a bound on its absolute error: GSL's own
// estimate plus the effect of rounding alpha to a double. Near alpha_n this error, not the solver, limits
// how well the amplitude y_free ~ sqrt(alpha - alpha_n) is determined.
struct ValueWithError {
  double value;
  double error;
};
ValueWithError linear_top_residual(double alpha);
// tau / tau0 of the linear solution at the free-end distance z: 2 J1(x) / x with x = 2 sqrt(alpha z).
double linear_slope_ratio(double alpha, double z);

struct CriticalValue {
  int mode;
  double j0;
  double alpha;
  double omega;  // rad/s for the given scales
};
std::vector<CriticalValue> critical_table(int modes, const PhysicalScales& scales);

// Linear mode n in the dimensionless arc coordinate s in [0, 1] (s = 0 at the top), normalised so that
// the free-end radius is 1. y vanishes at the top and has n - 1 sign changes on (0, 1).
struct LinearModeShape {
  int mode;
  double alpha;
  double radius(double s) const;  // y(s) / y(free end) = J0(2 sqrt(alpha (1 - s)))
  double slope(double s) const;   // t(s) / y(free end) = alpha * tau / tau0, from J1
};
LinearModeShape linear_mode(int n);

}  // namespace helicoseir::linear
