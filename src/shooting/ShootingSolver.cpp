#include "shooting/ShootingSolver.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <sstream>

#include "common/Errors.hpp"
#include "linear/BesselLinearization.hpp"
#include "shooting/FreeEndSeries.hpp"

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

auto make_stepper(const ShootingOptions& o, double tau0) {
  // Absolute tolerance scaled by the amplitude: the equation is odd in tau, so tiny shapes are solved
  // with the same relative accuracy as large ones.
  const double abs_tol = o.relative_tolerance * std::max(std::abs(tau0), 1e-30);
  return odeint::make_controlled(abs_tol, o.relative_tolerance, odeint::runge_kutta_fehlberg78<State>());
}

// Counts sign changes of alpha*y = tau + z tau' strictly inside (0, 1).
struct NodeCounter {
  int changes = 0;
  int steps = 0;
  double last = 0.0;
  void observe(const State& x, double z) {
    ++steps;
    if (z >= 1.0) return;
    const double ay = x[0] + z * x[1];
    if (ay != 0.0) {
      if (last != 0.0 && (ay > 0.0) != (last > 0.0)) ++changes;
      last = ay;
    }
  }
};

}  // namespace

ShootingSolver::ShootingSolver(ShootingOptions options) : options_(options) {}

Shot ShootingSolver::shoot(double tau0, double alpha) const {
  const double z0 = start_point(options_, alpha);
  const FreeEndSeries series(tau0, alpha, options_.series_order);
  State x = series_state(series, z0);
  NodeCounter counter;
  counter.observe(x, z0);
  odeint::integrate_adaptive(make_stepper(options_, tau0), ConfigurationEquation{alpha}, x, z0, 1.0, z0,
                             [&](const State& s, double z) { counter.observe(s, z); });
  Shot shot;
  shot.tau0 = tau0;
  shot.alpha = alpha;
  shot.residual = x[0] + x[1];
  shot.d_tau0 = x[2] + x[3];
  shot.d_alpha = x[4] + x[5];
  shot.interior_sign_changes = counter.changes;
  shot.steps = counter.steps;
  return shot;
}

Equilibrium ShootingSolver::describe(double tau0, double alpha, int samples) const {
  samples = std::max(samples, 2);
  const double z0 = start_point(options_, alpha);
  const FreeEndSeries series(tau0, alpha, options_.series_order);
  // Sample points in z ascending (s descending); those inside the series disc come from the series.
  std::vector<double> z(samples);
  for (int j = 0; j < samples; ++j) z[j] = static_cast<double>(j) / (samples - 1);
  std::vector<State> states(samples);
  std::vector<double> times{z0};
  for (int j = 0; j < samples; ++j) {
    if (z[j] <= z0) states[j] = series_state(series, z[j]);
    else times.push_back(z[j]);
  }
  State x = series_state(series, z0);
  std::size_t next = samples - (times.size() - 1);  // first sample beyond the series disc
  odeint::integrate_times(make_stepper(options_, tau0), ConfigurationEquation{alpha}, x, times.begin(),
                          times.end(), z0, [&](const State& s, double t) {
                            if (t > z0) states[next++] = s;
                          });
  const State& top = states.back();
  Equilibrium e;
  e.alpha = alpha;
  e.tau_free = tau0;
  e.y_free = tau0 / alpha;
  e.x_free = top[6];
  e.t_top = top[0];
  e.phi_top_deg = std::atan(top[0]) * 180.0 / M_PI;
  e.top_tension = std::sqrt(1.0 + top[0] * top[0]);
  e.residual = top[0] + top[1];
  const Shot shot = shoot(tau0, alpha);
  e.mode = tau0 == 0.0 ? 0 : shot.interior_sign_changes + 1;
  e.shape.resize(samples);
  for (int j = 0; j < samples; ++j) {
    const State& sj = states[samples - 1 - j];  // s ascending
    const double zj = z[samples - 1 - j];
    e.shape[j] = {1.0 - zj, top[6] - sj[6], (sj[0] + zj * sj[1]) / alpha, std::atan(sj[0]),
                  zj * std::sqrt(1.0 + sj[0] * sj[0])};
  }
  return e;
}

namespace {

// The deflated residual G = R / tau0 removes the vertical root; G and its derivative from one shot.
struct Deflated {
  double value;
  double slope;
  int sign_changes;
};

Deflated deflate(const Shot& shot) {
  return {shot.residual / shot.tau0, (shot.d_tau0 * shot.tau0 - shot.residual) / (shot.tau0 * shot.tau0),
          shot.interior_sign_changes};
}

// Free-end radii at which the scan samples G: geometric towards the branch points, uniform beyond.
std::vector<double> scan_grid(int refinement) {
  std::vector<double> grid;
  const int geometric = 12 * refinement;
  const int uniform = 100 * refinement;
  for (int i = 0; i < geometric; ++i) grid.push_back(1e-9 * std::pow(1e7, double(i) / geometric));
  for (int i = 0; i < uniform; ++i) grid.push_back(1e-2 + (1.0 - 1e-2 - 1e-9) * i / (uniform - 1));
  return grid;
}

}  // namespace

std::vector<double> ShootingSolver::scan_roots(double alpha) const {
  const int expected = linear::modes_below(alpha);
  std::vector<double> roots;
  for (int refinement = 1; refinement <= 16; refinement *= 2) {
    roots.clear();
    const std::vector<double> grid = scan_grid(refinement);
    double previous_y = 0.0;
    double previous_g = 0.0;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const double g = deflate(shoot(alpha * grid[i], alpha)).value;
      if (i > 0 && (g > 0.0) != (previous_g > 0.0)) roots.push_back(bracketed_root(alpha, previous_y, grid[i]));
      previous_y = grid[i];
      previous_g = g;
    }
    if (static_cast<int>(roots.size()) == expected) return roots;
  }
  std::ostringstream msg;
  msg << "the bracketing scan at alpha = " << alpha << " found " << roots.size() << " of the " << expected
      << " equilibria Kolodner's theorem predicts; try a tighter --rtol";
  throw ConvergenceError(msg.str());
}

double ShootingSolver::bracketed_root(double alpha, double y_lo, double y_hi) const {
  // Newton on G in tau0, kept inside the bracket by bisection (rtsafe).
  double lo = alpha * y_lo, hi = alpha * y_hi;
  const bool rising = deflate(shoot(lo, alpha)).value < 0.0;
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const Deflated g = deflate(shoot(t, alpha));
    if ((g.value < 0.0) == rising) lo = t; else hi = t;
    double next = t - g.value / g.slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - t);
    t = next;
    if (step <= 1e-12 * std::abs(t) || hi - lo <= 1e-15 * std::abs(t)) return t;
  }
  return t;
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
    if (std::abs(step) <= 1e-12 * std::abs(t)) {
      t += -deflate(shoot(t, alpha)).value / deflate(shoot(t, alpha)).slope;
      Equilibrium e = describe(t, alpha, samples);
      e.newton_iterations = it + 1;
      return e;
    }
  }
  std::ostringstream msg;
  msg << "Newton did not converge at alpha = " << alpha << " from tau_free = " << tau0_guess
      << " (|R/tau0| per iteration:" << history.str() << "); start closer, e.g. from the continuation";
  throw ConvergenceError(msg.str());
}

std::vector<Equilibrium> ShootingSolver::all_equilibria(double alpha, int samples) const {
  if (!(alpha > 0.0)) throw InputError("alpha must be > 0 (got " + std::to_string(alpha) + ")");
  std::vector<Equilibrium> result;
  for (const double tau0 : scan_roots(alpha)) result.push_back(describe(tau0, alpha, samples));
  return result;
}

Equilibrium ShootingSolver::solve(double alpha, int mode, int samples) const {
  if (!(alpha > 0.0)) throw InputError("alpha must be > 0 (got " + std::to_string(alpha) + ")");
  if (mode < 1) throw InputError("mode must be >= 1 (got " + std::to_string(mode) + ")");
  const double critical = linear::critical_alpha(mode);
  if (!(alpha > critical)) {
    std::ostringstream msg;
    msg.precision(15);
    msg << "mode " << mode << " does not exist at alpha = " << alpha << ": it needs alpha > alpha_" << mode
        << " = " << critical;
    throw InputError(msg.str());
  }
  for (const double tau0 : scan_roots(alpha)) {
    if (shoot(tau0, alpha).interior_sign_changes + 1 == mode) return describe(tau0, alpha, samples);
  }
  throw ConvergenceError("the scan at alpha = " + std::to_string(alpha) + " found no mode-" +
                         std::to_string(mode) + " equilibrium");
}

}  // namespace helicoseir::shooting
