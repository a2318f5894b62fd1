#include "shooting/ShootingSolver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/ContinuumReference.hpp"
#include "shooting/Odeint.hpp"
#include "shooting/FreeEndSeries.hpp"
#include "shooting/OnsetFormulation.hpp"

namespace helicoseir::shooting {
namespace odeint = boost::numeric::odeint;

namespace {

// tau, tau', d(tau, tau')/dtau0, d(tau, tau')/dalpha, and the depth integral of cos(phi).
using State = std::array<double, 7>;

struct ConfigurationEquation {
  double alpha;
  void operator()(const State& x, State& dxdz, double z) const {
    const double c2 = 1.0 / (1.0 + x[0] * x[0]);
    const double c = std::sqrt(c2);
    const double f = x[0] * c;
    const double df = c * c2;
    const double inv_z = 1.0 / z;
    dxdz[0] = x[1];
    dxdz[1] = -(2.0 * x[1] + alpha * f) * inv_z;
    dxdz[2] = x[3];
    dxdz[3] = -(2.0 * x[3] + alpha * df * x[2]) * inv_z;
    dxdz[4] = x[5];
    dxdz[5] = -(2.0 * x[5] + f + alpha * df * x[4]) * inv_z;
    dxdz[6] = c;
  }
};

double start_point(const ShootingOptions& o, double alpha) { return o.series_start / (1.0 + alpha); }

State series_state(const FreeEndSeries& series, double z) {
  const SeriesStart s = series.at(z);
  return {s.tau.value(), s.slope.value(), s.tau.derivatives()[0], s.slope.derivatives()[0],
          s.tau.derivatives()[1], s.slope.derivatives()[1], s.depth};
}

auto make_stepper(double relative_tolerance, double tau0) {
  // Absolute tolerance scaled by the amplitude: the equation is odd in tau, so tiny shapes are solved
  // with the same relative accuracy as large ones.
  const double abs_tol = relative_tolerance * std::max(std::abs(tau0), 1e-30);
  return odeint::make_controlled(abs_tol, relative_tolerance, odeint::runge_kutta_fehlberg78<State>());
}

// Node counts only need the signs of y at the steps and at the top: a loose tolerance is enough for
// bracketing.
constexpr double kBracketingTolerance = 1e-9;

// Counts sign changes of alpha*y = tau + z tau' at the integrator's steps, before and at the top.
struct NodeCounter {
  int changes = 0;
  int changes_to_top = 0;
  int steps = 0;
  double last = 0.0;
  void observe(const State& x, double z) {
    ++steps;
    const double ay = x[0] + z * x[1];
    if (ay == 0.0) return;
    const bool change = last != 0.0 && (ay > 0.0) != (last > 0.0);
    if (z >= 1.0) {
      changes_to_top = changes + (change ? 1 : 0);
      return;
    }
    if (change) ++changes;
    last = ay;
  }
};

}  // namespace

ShootingSolver::ShootingSolver(ShootingOptions options) : options_(options) {}

Shot ShootingSolver::shoot(double tau0, double alpha) const {
  return shoot_to_tolerance(tau0, alpha, options_.relative_tolerance);
}

Shot ShootingSolver::shoot_to_tolerance(double tau0, double alpha, double relative_tolerance) const {
  const double z0 = start_point(options_, alpha);
  const FreeEndSeries series(tau0, alpha, options_.series_order);
  State x = series_state(series, z0);
  NodeCounter counter;
  counter.observe(x, z0);
  odeint::integrate_adaptive(make_stepper(relative_tolerance, tau0), ConfigurationEquation{alpha}, x, z0, 1.0, z0,
                             [&](const State& s, double z) { counter.observe(s, z); });
  Shot shot;
  shot.tau0 = tau0;
  shot.alpha = alpha;
  shot.residual = x[0] + x[1];
  shot.d_tau0 = x[2] + x[3];
  shot.d_alpha = x[4] + x[5];
  shot.interior_sign_changes = counter.changes;
  shot.zeros_to_top = counter.changes_to_top;
  shot.tau_top = x[0];
  shot.depth = x[6];
  shot.steps = counter.steps;
  return shot;
}

Equilibrium ShootingSolver::describe(double tau0, double alpha, int samples) const {
  samples = std::max(samples, 2);
  const double z0 = start_point(options_, alpha);
  const FreeEndSeries series(tau0, alpha, options_.series_order);
  // The requested samples (z ascending, s descending) merged with a fixed grid of kDepthGrid steps: the
  // Fehlberg 7(8) error estimate is blind to pure quadratures such as the depth, so its steps are bounded
  // by the grid to resolve x. Points inside the series disc come from the series.
  constexpr int kDepthGrid = 200;
  std::vector<double> z(samples);
  for (int j = 0; j < samples; ++j) z[j] = static_cast<double>(j) / (samples - 1);
  std::vector<std::pair<double, int>> stops;  // (z, sample index or -1)
  for (int j = 0; j < samples; ++j) stops.emplace_back(z[j], j);
  for (int k = 1; k < kDepthGrid; ++k) stops.emplace_back(static_cast<double>(k) / kDepthGrid, -1);
  std::sort(stops.begin(), stops.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  });
  std::vector<State> states(samples);
  std::vector<double> times{z0};
  std::vector<int> sample_at{-1};
  for (const auto& [zk, j] : stops) {
    if (zk <= z0) {
      if (j >= 0) states[j] = series_state(series, zk);
    } else if (zk > times.back()) {
      times.push_back(zk);
      sample_at.push_back(j);
    }
  }
  State x = series_state(series, z0);
  std::size_t next = 0;
  auto stepper = make_stepper(options_.relative_tolerance, tau0);
  odeint::integrate_times(std::ref(stepper), ConfigurationEquation{alpha}, x, times.begin(), times.end(), z0,
                          [&](const State& s, double) {
                            if (sample_at[next] >= 0) states[sample_at[next]] = s;
                            ++next;
                          });
  const State& top = states.back();
  Equilibrium e = summarize(tau0, alpha);
  e.x_free = top[6];  // from the grid-bounded integration (see above)
  e.shape.resize(samples);
  for (int j = 0; j < samples; ++j) {
    const State& sj = states[samples - 1 - j];  // s ascending
    const double zj = z[samples - 1 - j];
    e.shape[j] = {1.0 - zj, top[6] - sj[6], (sj[0] + zj * sj[1]) / alpha, std::atan(sj[0]),
                  zj * std::sqrt(1.0 + sj[0] * sj[0])};
  }
  return e;
}

std::vector<std::array<double, 2>> ShootingSolver::slopes_at(double tau0, double alpha,
                                                             const std::vector<double>& z) const {
  const double z0 = start_point(options_, alpha);
  const FreeEndSeries series(tau0, alpha, options_.series_order);
  std::vector<std::array<double, 2>> result(z.size());
  std::size_t next = 0;
  for (; next < z.size() && z[next] <= z0; ++next) {
    const State s = series_state(series, z[next]);
    result[next] = {s[0], s[1]};
  }
  if (next == z.size()) return result;
  std::vector<double> times{z0};
  times.insert(times.end(), z.begin() + static_cast<std::ptrdiff_t>(next), z.end());
  State x = series_state(series, z0);
  bool started = false;  // the observer sees the start point z0 first
  auto stepper = make_stepper(options_.relative_tolerance, tau0);
  odeint::integrate_times(std::ref(stepper), ConfigurationEquation{alpha}, x, times.begin(), times.end(), z0,
                          [&](const State& s, double) {
                            if (started) result[next++] = {s[0], s[1]};
                            started = true;
                          });
  return result;
}

Equilibrium ShootingSolver::summarize(double tau0, double alpha) const { return summarize(shoot(tau0, alpha)); }

Equilibrium ShootingSolver::summarize(const Shot& shot) {
  Equilibrium e;
  e.alpha = shot.alpha;
  e.mode = shot.tau0 == 0.0 ? 0 : shot.interior_sign_changes + 1;
  e.tau_free = shot.tau0;
  e.y_free = shot.tau0 / shot.alpha;
  e.x_free = shot.depth;
  e.t_top = shot.tau_top;
  e.phi_top_deg = std::atan(shot.tau_top) * 180.0 / M_PI;
  e.top_tension = std::sqrt(1.0 + shot.tau_top * shot.tau_top);
  e.residual = shot.residual;
  return e;
}

namespace {

// The deflated residual G = R / tau0 removes the vertical root; G and its derivative from one shot.
struct Deflated {
  double value;
  double slope;
};

Deflated deflate(const Shot& shot) {
  return {shot.residual / shot.tau0, (shot.d_tau0 * shot.tau0 - shot.residual) / (shot.tau0 * shot.tau0)};
}

}  // namespace

// Below this relative distance from alpha_n the direct residual loses more than 1e-10 of y_free to
// cancellation (its error is about 1e-13 / (2 distance)), so the onset formulation takes over.
constexpr double kOnsetDistance = 1e-3;

ShootingSolver::Root ShootingSolver::onset_mode_root(double alpha, int mode) const {
  const OnsetRoot root = onset_root(alpha, options_.relative_tolerance);
  if (!(root.relative_error <= options_.accuracy)) {
    const double critical = linear::critical_alpha(mode);
    std::ostringstream msg;
    msg.precision(3);
    msg << "alpha lies only " << alpha / critical - 1.0 << " (relative) above alpha_" << mode
        << ": there y_free ~ sqrt(alpha - alpha_" << mode << ") is determined only to " << root.relative_error
        << " relative, by the rounding of alpha to a double (the required accuracy is " << options_.accuracy;
    msg.precision(17);
    msg << "); y_free = " << root.tau0 / alpha << " to that accuracy. Accept it by raising the accuracy bound"
        << " (--accuracy), or choose an alpha farther from alpha_" << mode << " = " << critical;
    throw ConvergenceError(msg.str());
  }
  return {root.tau0, root.iterations};
}

ShootingSolver::Root ShootingSolver::mode_root(double alpha, int mode) const {
  if (alpha / linear::critical_alpha(mode) - 1.0 < kOnsetDistance) return onset_mode_root(alpha, mode);
  // The count is >= mode for the smallest amplitudes (linear theory) and 0 for a nearly horizontal end.
  double lo = 1e-12, hi = 1.0 - 1e-12;
  const auto zeros = [&](double y) { return shoot_to_tolerance(alpha * y, alpha, kBracketingTolerance).zeros_to_top; };
  if (zeros(lo) < mode) {
    std::ostringstream msg;
    msg.precision(15);
    msg << "alpha = " << alpha << " is too close to alpha_" << mode << " = " << linear::critical_alpha(mode)
        << ": the mode-" << mode << " amplitude is below the smallest resolvable free-end radius 1e-12";
    throw ConvergenceError(msg.str());
  }
  if (zeros(hi) >= mode) {
    throw ConvergenceError("no mode-" + std::to_string(mode) + " bracket at alpha = " + std::to_string(alpha) +
                           ": the free-end slope range is exhausted; try a tighter tolerance");
  }
  while (hi - lo > 0.05 * hi) {
    const double mid = 0.5 * (lo + hi);
    (zeros(mid) >= mode ? lo : hi) = mid;
  }
  return bracketed_root(alpha, lo, hi);
}

ShootingSolver::Root ShootingSolver::bracketed_root(double alpha, double y_lo, double y_hi) const {
  // Newton on G in tau0, kept inside the bracket by bisection (rtsafe).
  double lo = alpha * y_lo, hi = alpha * y_hi;
  const bool rising = deflate(shoot_to_tolerance(lo, alpha, kBracketingTolerance)).value < 0.0;
  double t = 0.5 * (lo + hi);
  for (int it = 1; it <= 200; ++it) {
    const Deflated g = deflate(shoot(t, alpha));
    if ((g.value < 0.0) == rising) lo = t; else hi = t;
    double next = t - g.value / g.slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - t);
    t = next;
    if (step <= 1e-12 * std::abs(t) || hi - lo <= 1e-15 * std::abs(t)) return {t, it};
  }
  std::ostringstream msg;
  msg << "Newton in the bracket tau_free in [" << lo << ", " << hi << "] at alpha = " << alpha
      << " did not converge in 200 iterations; try a tighter tolerance";
  throw ConvergenceError(msg.str());
}

Equilibrium ShootingSolver::refine(double alpha, double tau0_guess, int samples) const {
  double t = tau0_guess;
  std::ostringstream history;
  for (int it = 1; it <= options_.max_newton_iterations; ++it) {
    const Deflated g = deflate(shoot(t, alpha));
    double step = -g.value / g.slope;
    if (!std::isfinite(step)) break;
    // Stay on the same side of the vertical state and below the horizontal free end.
    step = std::clamp(step, -0.5 * std::abs(t), 0.5 * (alpha - std::abs(t)));
    t += step;
    history << " " << std::abs(g.value);
    // Newton converges quadratically here: after a step this small, t is at the rounding floor.
    if (std::abs(step) <= 1e-12 * std::abs(t)) {
      Equilibrium e = describe(t, alpha, samples);
      e.newton_iterations = it;
      return e;
    }
  }
  std::ostringstream msg;
  msg << "Newton did not converge at alpha = " << alpha << " from tau_free = " << tau0_guess
      << " (|R/tau0| per iteration:" << history.str() << "); start closer, e.g. from the continuation";
  throw ConvergenceError(msg.str());
}

Equilibrium ShootingSolver::describe(const Root& root, double alpha, int samples) const {
  Equilibrium e = describe(root.tau0, alpha, samples);
  e.newton_iterations = root.iterations;
  return e;
}

std::vector<Equilibrium> ShootingSolver::all_equilibria(double alpha, int samples) const {
  if (!(alpha > 0.0)) throw InputError("alpha must be > 0 (got " + std::to_string(alpha) + ")");
  std::vector<Equilibrium> result;
  const int modes = ContinuumReference().modes_at(alpha);
  for (int n = 1; n <= modes; ++n) result.push_back(describe(mode_root(alpha, n), alpha, samples));
  return result;
}

Equilibrium ShootingSolver::solve(double alpha, int mode, int samples) const {
  if (!(alpha > 0.0)) throw InputError("alpha must be > 0 (got " + std::to_string(alpha) + ")");
  if (mode < 1) throw InputError("mode must be >= 1 (got " + std::to_string(mode) + ")");
  const ContinuumReference continuum;
  if (!continuum.mode_exists(mode, alpha)) {
    const double critical = continuum.critical_alpha(mode);
    std::ostringstream msg;
    msg.precision(15);
    msg << "mode " << mode << " does not exist at alpha = " << alpha << ": it needs alpha > alpha_" << mode
        << " = " << critical;
    throw InputError(msg.str());
  }
  Equilibrium e = describe(mode_root(alpha, mode), alpha, samples);
  if (e.mode != mode) {
    throw ConvergenceError("the mode-" + std::to_string(mode) + " bracket at alpha = " + std::to_string(alpha) +
                           " converged to a mode-" + std::to_string(e.mode) + " shape; try a tighter tolerance");
  }
  // The top condition must hold to far better than any reported digit; anything else is not a solution.
  if (!(std::abs(e.residual) <= 1e-8 * std::abs(e.tau_free))) {
    std::ostringstream msg;
    msg << "the mode-" << mode << " solution at alpha = " << alpha << " leaves the top residual R = " << e.residual
        << " at tau_free = " << e.tau_free << "; try a tighter tolerance";
    throw ConvergenceError(msg.str());
  }
  return e;
}

}  // namespace helicoseir::shooting
