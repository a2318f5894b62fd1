#pragma once
// Shooting for the planar helicoseir (paper eq. 10) in the free-end coordinate z = 1 - s/l:
//   z tau'' + 2 tau' + alpha f(tau) = 0,  f(tau) = tau / sqrt(1 + tau^2),  tau(z) = tan(phi(s)).
// The integration starts at the regular-singular free end from FreeEndSeries, carries the variational
// equations for d/d(tau0, alpha), and ends at the top with the residual R = tau(1) + tau'(1) = alpha y(top).
// Equilibria are the zeros of R(tau0, alpha). All quantities are dimensionless (l = g = 1).
#include <array>
#include <vector>

namespace helicoseir::shooting {

struct ShootingOptions {
  double relative_tolerance = 1e-13;  // Runge-Kutta-Fehlberg 7(8) error control
  int series_order = 14;              // terms of the free-end series
  double series_start = 1e-2;         // z0 = series_start / (1 + alpha)
  int max_newton_iterations = 40;
  // solve() refuses (ConvergenceError) an amplitude whose relative error bound exceeds this. It matters only
  // right above a branch point, where y_free ~ sqrt(alpha - alpha_n) inherits the rounding of alpha.
  double accuracy = 1e-10;
};

// One shot: residual, its exact derivatives, the shape's node counts, the top slope and the depth.
struct Shot {
  double tau0 = 0.0;
  double alpha = 0.0;
  double residual = 0.0;        // R = tau(1) + tau'(1)
  double d_tau0 = 0.0;          // dR/dtau0
  double d_alpha = 0.0;         // dR/dalpha
  int interior_sign_changes = 0;  // sign changes of y before the top: the mode - 1 at an equilibrium
  int zeros_to_top = 0;           // zeros of y on (0, 1], top included: drops by one at each equilibrium
  int steps = 0;
  double tau_top = 0.0;           // tau(1): tan of the top slope
  double depth = 0.0;             // integral_0^1 cos(phi) dz: depth of the free end below the top
};

struct ShapeSample {
  double s;        // arc length from the top, / l
  double x;        // depth below the top, / l
  double y;        // signed distance from the axis, / l
  double phi;      // slope angle from the vertical, rad
  double tension;  // / (mu g l)
};

struct Equilibrium {
  double alpha = 0.0;
  int mode = 0;               // 1 + interior sign changes of y (0: vertical state)
  double tau_free = 0.0;      // tan of the free-end slope
  double y_free = 0.0;        // free-end radius / l
  double x_free = 0.0;        // free-end depth / l
  double t_top = 0.0;         // tan of the top slope
  double phi_top_deg = 0.0;   // top slope angle, degrees
  double top_tension = 0.0;   // / (mu g l)
  double residual = 0.0;      // R at the solution
  // Iterations of the root finder: Newton (refine), the safeguarded Newton in the mode's bracket, or within
  // 1e-3 of alpha_n the TOMS 748 steps of the onset formulation (solve); 0 for a shape only described.
  int newton_iterations = 0;
  std::vector<ShapeSample> shape;
};

class ShootingSolver {
 public:
  explicit ShootingSolver(ShootingOptions options = {});

  const ShootingOptions& options() const { return options_; }

  // Integrates from the free end to the top.
  Shot shoot(double tau0, double alpha) const;

  // Newton on the deflated residual R / tau0 from a starting guess (the vertical root is excluded).
  // Throws ConvergenceError with a diagnosis if it does not converge.
  Equilibrium refine(double alpha, double tau0_guess, int samples = 201) const;

  // The mode-n equilibrium at alpha > alpha_n from scratch. Zeros of y enter through the top one at a
  // time, exactly at the equilibria, so the mode-n root is where zeros_to_top drops from n to n - 1:
  // bisection on that count in the free-end radius brackets it, safeguarded Newton finishes it.
  // Within 1e-3 (relative) of alpha_n the onset formulation (OnsetFormulation.hpp) replaces the bracket.
  // Throws InputError when the mode does not exist at alpha.
  Equilibrium solve(double alpha, int mode, int samples = 201) const;

  // Every non-trivial equilibrium with y_free > 0 at alpha (modes 1 to the number of alpha_n < alpha).
  std::vector<Equilibrium> all_equilibria(double alpha, int samples = 201) const;

  // The equilibrium quantities and shape sampled at `samples` points equally spaced in s.
  Equilibrium describe(double tau0, double alpha, int samples) const;
  // (tau, dtau/dz) at each of the strictly ascending free-end coordinates z in (0, 1], from one integration
  // that stops exactly at them (the series inside its disc): for root finding on the shape between samples.
  std::vector<std::array<double, 2>> slopes_at(double tau0, double alpha, const std::vector<double>& z) const;
  // The equilibrium quantities without the shape, from a single shot (the cheap form for branch points).
  Equilibrium summarize(double tau0, double alpha) const;
  // The same from a shot already taken.
  static Equilibrium summarize(const Shot& shot);

 private:
  Shot shoot_to_tolerance(double tau0, double alpha, double relative_tolerance) const;
  // The free-end slope of a mode and the iterations of the root finder that found it.
  struct Root {
    double tau0;
    int iterations;
  };
  Root mode_root(double alpha, int mode) const;
  Root onset_mode_root(double alpha, int mode) const;
  Root bracketed_root(double alpha, double y_lo, double y_hi) const;
  // The equilibrium at a root, with the root finder's iterations as its newton_iterations.
  Equilibrium describe(const Root& root, double alpha, int samples) const;
  ShootingOptions options_;
};

}  // namespace helicoseir::shooting
