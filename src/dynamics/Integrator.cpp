#include "dynamics/Integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/Errors.hpp"

namespace helicoseir::dynamics {

namespace {

// Step-size factor from a local error norm; the displacement error of a second-order scheme is O(h^3).
double step_factor(double error, double lowest, double highest) {
  if (error <= 0.0) return highest;
  return std::clamp(0.9 * std::pow(error, -1.0 / 3.0), lowest, highest);
}

void record(IntegrationStats& stats, double h) {
  ++stats.steps;
  stats.smallest_step = std::min(stats.smallest_step, h);
  stats.largest_step = std::max(stats.largest_step, h);
}

[[noreturn]] void fail(const char* why, const State& s, double h, const NewtonReport& r, double error) {
  std::ostringstream m;
  m << "time integration stopped at t = " << s.t << ": " << why << " (step " << h << ", last Newton "
    << "iterations " << r.iterations << ", relative correction " << r.last_correction << ", error norm "
    << error << "); try a smaller initial step, looser tolerances, more elements or a lower omega";
  throw ConvergenceError(m.str());
}

}  // namespace

double error_norm(const Vector& e, const Vector& q0, const Vector& q1, double rtol, double atol,
                  const Eigen::ArrayXd& weights) {
  const double watched = (weights > 0.0).count();
  if (watched == 0.0) return 0.0;
  const Eigen::ArrayXd scale = atol + rtol * q0.array().abs().max(q1.array().abs());
  return std::sqrt((weights * e.array() / scale).square().sum() / watched);
}

IntegrationStats integrate_fixed(GeneralizedAlpha& stepper, State& state, double t_end, long steps,
                                 const Observer& observe, NewtonFailure on_failure) {
  IntegrationStats stats;
  if (observe) observe(state);
  const double t0 = state.t;
  const double h = (t_end - t0) / static_cast<double>(steps);
  State next;
  for (long k = 1; k <= steps; ++k) {
    const NewtonReport r = stepper.step(state, h, next);
    stats.newton_iterations += r.iterations;
    if (!r.converged && on_failure == NewtonFailure::Stop) {
      ++stats.rejected_steps;
      stats.completed = false;
      return stats;
    }
    if (!r.converged) fail("Newton did not converge at a fixed step", state, h, r, 0.0);
    next.t = t0 + static_cast<double>(k) * h;
    std::swap(state, next);
    record(stats, h);
    if (observe) observe(state);
  }
  return stats;
}

IntegrationStats integrate_adaptive(GeneralizedAlpha& stepper, State& state, double t_end,
                                    const StepControl& control, const Observer& observe) {
  IntegrationStats stats;
  if (observe) observe(state);
  double h = std::min(control.initial_step, control.max_step);
  const Eigen::ArrayXd weights = stepper.system().error_weights();
  State next;
  while (state.t < t_end) {
    const double remaining = t_end - state.t;
    // Stretching to the end avoids a sliver step whose error estimate is meaningless.
    const bool last = remaining <= 1.01 * h;
    const double step = last ? remaining : h;
    const NewtonReport r = stepper.step(state, step, next);
    stats.newton_iterations += r.iterations;
    double error = std::numeric_limits<double>::infinity();
    if (r.converged) {
      error = error_norm(stepper.local_error(state, next, step), state.q, next.q, control.relative_tolerance,
                         control.absolute_tolerance, weights);
    }
    if (r.converged && error <= 1.0) {
      if (last) next.t = t_end;
      std::swap(state, next);
      record(stats, step);
      if (observe) observe(state);
      if (stats.steps >= control.max_steps && state.t < t_end) fail("too many steps", state, step, r, error);
      // A Newton solve that needed most of its iterations signals a step near its limit.
      const bool newton_strained = r.iterations > stepper.options().max_newton_iterations / 2;
      h = std::min(step * step_factor(error, 0.2, newton_strained ? 1.0 : 2.0), control.max_step);
      continue;
    }
    ++stats.rejected_steps;
    h = r.converged ? step * step_factor(error, 0.2, 0.9) : 0.25 * step;
    if (h < control.min_step) {
      fail(r.converged ? "the local error stays above tolerance" : "Newton does not converge", state, h, r,
           error);
    }
  }
  return stats;
}

UniformSampler::UniformSampler(double t0, double dt, Observer emit) : t0_(t0), dt_(dt), emit_(std::move(emit)) {}

void UniformSampler::operator()(const State& s) {
  const auto sample_time = [&] { return t0_ + static_cast<double>(next_index_) * dt_; };
  if (!has_previous_) {
    has_previous_ = true;
    previous_ = s;
    if (std::abs(s.t - t0_) <= 1e-12 * std::max(1.0, std::abs(t0_))) {
      emit_(s);
      ++next_index_;
    }
    return;
  }
  const double h = s.t - previous_.t;
  // Sample times within round-off of the step's end belong to this step.
  const double slack = 1e-9 * h;
  while (sample_time() <= s.t + slack) {
    const double t = std::min(sample_time(), s.t);
    const double th = (t - previous_.t) / h;
    const double h00 = (1.0 + 2.0 * th) * (1.0 - th) * (1.0 - th);
    const double h10 = th * (1.0 - th) * (1.0 - th);
    const double h01 = th * th * (3.0 - 2.0 * th);
    const double h11 = th * th * (th - 1.0);
    State out;
    out.t = t;
    out.q = h00 * previous_.q + (h10 * h) * previous_.v + h01 * s.q + (h11 * h) * s.v;
    out.v = (1.0 - th) * previous_.v + th * s.v;
    out.a = (1.0 - th) * previous_.a + th * s.a;
    emit_(out);
    ++next_index_;
  }
  previous_ = s;
}

}  // namespace helicoseir::dynamics
