#pragma once
// Drivers that advance a GeneralizedAlpha stepper over an interval: with a fixed step, or with the
// step size chosen from the local error estimate. Observers see every accepted state; UniformSampler
// turns that into states at equally spaced output times.
#include <functional>
#include <limits>

#include "dynamics/GeneralizedAlpha.hpp"

namespace helicoseir::dynamics {

struct StepControl {
  double initial_step = 1e-3;
  double min_step = 1e-10;
  double max_step = std::numeric_limits<double>::infinity();
  double relative_tolerance = 1e-5;  // local displacement error per step
  double absolute_tolerance = 1e-7;  // in the units of q
  long max_steps = 100'000'000;
};

struct IntegrationStats {
  long steps = 0;              // accepted
  long rejected_steps = 0;     // error too large or Newton failed
  long newton_iterations = 0;  // over all attempts, one factorization each
  double smallest_step = std::numeric_limits<double>::infinity();
  double largest_step = 0.0;
  bool completed = true;       // false: integrate_fixed stopped at a failed step (NewtonFailure::Stop)
};

using Observer = std::function<void(const State&)>;

// What integrate_fixed does when Newton fails at its step: throw ConvergenceError, or stop there, `state`
// the last accepted one and the stats not completed, for the caller to go on another way.
enum class NewtonFailure { Throw, Stop };

// Fixed step h = (t_end - t) / steps.
IntegrationStats integrate_fixed(GeneralizedAlpha& stepper, State& state, double t_end, long steps,
                                 const Observer& observe = {}, NewtonFailure on_failure = NewtonFailure::Throw);

// Adaptive step on the weighted RMS of the local error; throws ConvergenceError when the step would
// fall below min_step.
IntegrationStats integrate_adaptive(GeneralizedAlpha& stepper, State& state, double t_end,
                                    const StepControl& control, const Observer& observe = {});

// RMS over the watched coordinates of w_i e_i / (atol + rtol max(|q0_i|, |q1_i|)), w = error weights.
double error_norm(const Vector& e, const Vector& q0, const Vector& q1, double rtol, double atol,
                  const Eigen::ArrayXd& weights);

// Calls `emit` at t0, t0 + dt, ... with states interpolated between accepted steps (cubic Hermite in q
// from q and v, linear in v and a), so outputs do not depend on where the steps fell.
class UniformSampler {
 public:
  UniformSampler(double t0, double dt, Observer emit);
  void operator()(const State& s);

 private:
  double t0_, dt_;
  long next_index_ = 0;
  Observer emit_;
  State previous_;
  bool has_previous_ = false;
};

}  // namespace helicoseir::dynamics
