#include "dynamics/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ancf/ModalStability.hpp"
#include "chain/PaperCases.hpp"
#include "ancf/StaticSolver.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "dynamics/RotatingChain.hpp"
#include "dynamics/RunRecording.hpp"
#include "shooting/ShootingSolver.hpp"

namespace helicoseir::dynamics {

namespace {

// Most unstable (lowest) eigenpair of K v = lambda M v at q, the vector scaled to max |y| = 1 with a
// non-negative free-end y so that the sign of a perturbation means the same thing on every mesh.
struct UnstableDirection {
  double lambda = 0.0;
  int unstable = 0;
  Vector m_normalized;  // M-orthonormal eigenvector
  Vector shape;         // max |y| = 1
  double scale = 1.0;   // shape = m_normalized / scale
};

UnstableDirection lowest_mode(const SimulatedModel& model, const Vector& q) {
  const auto& p = model.chain();
  const double lower_bound = -(p.omega * p.omega + p.gravity / p.length);
  const ancf::ModalResult modal = ancf::modal_analysis(model.tangent_stiffness(q), model.mass(), lower_bound);
  UnstableDirection d;
  d.lambda = modal.eigenvalues.front();
  d.unstable = modal.unstable_count;
  d.m_normalized = modal.eigenvectors.col(0);
  if (free_end_radius(model, d.m_normalized) < 0.0) d.m_normalized = -d.m_normalized;
  d.scale = 0.0;
  for (const auto& point : model.centerline(d.m_normalized, 8)) d.scale = std::max(d.scale, std::abs(point[1]));
  d.shape = d.m_normalized / d.scale;
  return d;
}

[[noreturn]] void stop_at_step_cap(const ChainSimulationOptions& o, const WorkEstimate& work, double t) {
  const chain::ChainProperties& c = o.cable;
  std::ostringstream m;
  m << "time integration stopped at its hard cap of " << work.step_cap << " steps, at t = " << format_number(t, 6)
    << " of " << format_number(o.duration, 6) << " (a mean step of "
    << format_number(t / static_cast<double>(work.step_cap), 3) << "; the cap is " << o.limits.base_steps << " + "
    << format_number(o.limits.steps_per_time) << " per unit of time, at most "
    << format_number(o.limits.max_element_steps) << " / elements): the motion needs smaller steps than the cap "
    << "allows (time unit sqrt(l/g) = " << format_number(std::sqrt(c.length / c.gravity), 3)
    << ", EA / (mu g l) = " << format_number(c.axial_stiffness / (c.density * c.gravity * c.length), 3)
    << "); shorten the time span, or use fewer elements, a less stiff or a longer chain";
  throw ConvergenceError(m.str());
}

}  // namespace

RunIntegration integrate_run(GeneralizedAlpha& stepper, State& state, const ChainSimulationOptions& o,
                             const WorkEstimate& work, const Observer& sample, const ProgressCallback& progress,
                             long fixed_steps) {
  long steps = -1;  // the observer sees the start state first
  const Observer observe = [&](const State& s) {
    sample(s);
    ++steps;
    if (steps >= work.step_cap && s.t < o.duration) stop_at_step_cap(o, work, s.t);
    if (progress && steps % kProgressSteps == 0) progress(s.t, steps);
  };
  RunIntegration run;
  if (fixed_steps <= 0) {
    run.stats = integrate_adaptive(stepper, state, o.duration, o.control, observe);
    return run;
  }
  run.stats = integrate_fixed(stepper, state, o.duration, fixed_steps, observe, NewtonFailure::Stop);
  if (run.stats.completed) return run;
  run.handover_time = state.t;
  run.stats.completed = true;
  GeneralizedAlpha dissipative(stepper.system(), o.stepper);
  state = dissipative.initial_state(state.t, state.q, state.v);  // the acceleration of the equation of motion
  bool start_seen = false;  // the observers had the start state already, as the last fixed step's end
  const IntegrationStats rest = integrate_adaptive(dissipative, state, o.duration, o.control, [&](const State& s) {
    if (start_seen) observe(s);
    start_seen = true;
  });
  run.stats.steps += rest.steps;
  run.stats.rejected_steps += rest.rejected_steps;
  run.stats.newton_iterations += rest.newton_iterations;
  run.stats.smallest_step = std::min(run.stats.smallest_step, rest.smallest_step);
  run.stats.largest_step = std::max(run.stats.largest_step, rest.largest_step);
  return run;
}

void validate(const ChainSimulationOptions& o) {
  const auto reject = [](const std::string& what) { throw InputError(what); };
  std::ostringstream m;  // at most one message: each branch throws
  // Shorter than the smallest step, the step's mass term c M ~ M / h^2 overflows (1e-300 gave a NaN).
  if (!(o.duration >= o.control.min_step) || !std::isfinite(o.duration)) {
    m << "duration = " << o.duration << " is out of range: it must be finite and >= the smallest step "
      << o.control.min_step;
    reject(m.str());
  }
  if (!(o.sample_interval > 0.0) || !(o.sample_interval <= o.duration)) {
    m << "sample interval = " << o.sample_interval << " is out of range: it must lie in (0, duration = "
      << o.duration << "]";
    reject(m.str());
  }
  if (!(o.damping >= 0.0) || !std::isfinite(o.damping)) {
    m << "damping gamma = " << o.damping << " is out of range: it must be >= 0 (1/time)";
    reject(m.str());
  }
  if (o.perturbation && (!std::isfinite(*o.perturbation) || std::abs(*o.perturbation) > 0.5)) {
    m << "perturbation = " << *o.perturbation << " is out of range: |EPS| <= 0.5 (a fraction of the length)";
    reject(m.str());
  }
  if (o.duration / o.sample_interval > o.limits.max_samples) {
    m << "duration / sample interval = " << o.duration / o.sample_interval << " samples is too many: at most "
      << o.limits.max_samples;
    reject(m.str());
  }
  const WorkEstimate work = estimate_work(o);
  if (!work.affordable) {
    m << "the run needs at least " << work.minimal_steps << " steps (duration " << format_number(o.duration)
      << " / largest step " << format_number(o.control.max_step) << ") of " << o.elements
      << " elements, more than half of " << format_number(o.limits.max_element_steps)
      << " steps x elements: shorten the duration or use fewer elements";
    reject(m.str());
  }
}

WorkEstimate estimate_work(const ChainSimulationOptions& o) {
  const WorkLimits& limits = o.limits;
  // Doubles first: the options may ask for more than any integer holds; the casts come after the clamps.
  const double samples = std::floor(std::min(o.duration / o.sample_interval, limits.max_samples) + 1e-9) + 1.0;
  const double minimal_steps = std::ceil(std::min(o.duration / o.control.max_step, limits.max_element_steps));
  const double elements = std::max(1, o.elements);
  const double cap = std::min(static_cast<double>(limits.base_steps) + limits.steps_per_time * o.duration,
                              limits.max_element_steps / elements);
  const double configurations_allowed = std::max(2.0, std::floor(limits.max_configuration_nodes / (elements + 1.0)));
  const double sizes = static_cast<double>(std::numeric_limits<std::size_t>::max());

  WorkEstimate w;
  w.samples = static_cast<std::size_t>(samples);
  w.minimal_steps = std::max(1L, static_cast<long>(minimal_steps));
  w.step_cap = std::max(1L, static_cast<long>(cap));
  w.max_configurations = static_cast<std::size_t>(std::min(configurations_allowed, sizes));
  w.configuration_stride = thinning_stride(w.samples, 1.0, w.max_configurations);
  w.configurations = thinned_count(w.samples, w.configuration_stride);
  w.affordable = static_cast<double>(w.minimal_steps) * elements <= 0.5 * limits.max_element_steps;
  return w;
}

std::size_t thinning_stride(std::size_t count, double wanted, std::size_t limit) {
  if (count == 0) return 1;
  const std::size_t fewest = count <= limit ? 1 : (count - 1) / limit + 1;
  // A stride of `count` or more keeps the first item only: clamping there keeps the cast defined.
  const double rounded = std::max(1.0, std::round(wanted));
  const std::size_t asked = rounded < static_cast<double>(count) ? static_cast<std::size_t>(rounded) : count;
  return std::max(fewest, asked);
}

std::size_t thinned_count(std::size_t count, std::size_t stride) { return count == 0 ? 0 : (count - 1) / stride + 1; }

ChainSimulationOptions paper_case(int mode) {
  for (const chain::PaperCase& c : chain::kPaperCases) {
    if (c.mode != mode) continue;
    ChainSimulationOptions o;
    o.cable = chain::kPaperChain.properties(c.omega);
    o.mode = mode;
    o.damping = chain::kPaperChain.damping;
    return o;
  }
  std::ostringstream m;
  m << "paper case mode = " << mode << " does not exist: the paper simulates forms 2 and 3";
  throw InputError(m.str());
}

template <ancf::DiscreteChainModel Model>
Vector shooting_shape(const Model& model, int mode, const shooting::ShootingOptions& options) {
  const shooting::ShootingSolver solver(options);
  // Shape samples much denser than the nodes, so that interpolating them adds nothing to the mesh error.
  const int samples = std::max(401, 16 * model.elements() + 1);
  return model.from_equilibrium(solver.solve(model.chain().alpha(), mode, samples));
}

template <ancf::DiscreteChainModel Model>
Vector discrete_equilibrium(const Model& model, int mode, const shooting::ShootingOptions& options) {
  return ancf::solve_static(model, shooting_shape(model, mode, options)).q;
}

template <ancf::DiscreteChainModel Model>
StartForms start_forms(const Model& model, const ChainSimulationOptions& o) {
  StartForms f;
  f.shooting = shooting_shape(model, o.mode, o.shooting);
  f.equilibrium = ancf::solve_static(model, f.shooting).q;
  f.y_free_equilibrium = free_end_radius(model, f.equilibrium);
  const Vector first_form = o.mode == 1 ? f.equilibrium : discrete_equilibrium(model, 1, o.shooting);
  f.y_free_mode1 = std::abs(free_end_radius(model, first_form));
  return f;
}

template StartForms start_forms(const ancf::CableModel<2>&, const ChainSimulationOptions&);
template StartForms start_forms(const ancf::CableModel<3>&, const ChainSimulationOptions&);
template Vector shooting_shape(const ancf::CableModel<2>&, int, const shooting::ShootingOptions&);
template Vector shooting_shape(const ancf::CableModel<3>&, int, const shooting::ShootingOptions&);
template Vector discrete_equilibrium(const ancf::CableModel<2>&, int, const shooting::ShootingOptions&);
template Vector discrete_equilibrium(const ancf::CableModel<3>&, int, const shooting::ShootingOptions&);

ChainSimulation simulate_chain(const ChainSimulationOptions& o, const ProgressCallback& progress) {
  validate(o);
  const recording::Clock::time_point setup_start = recording::Clock::now();
  ChainSimulation result;
  const Vector plain_start = recording::prepare(o, result);
  const SimulatedModel& model = *result.model;
  const RotatingChain<SimulatedModel> system(model, o.damping);
  const double l = o.cable.length;

  const UnstableDirection direction = lowest_mode(model, result.start_equilibrium);
  result.lowest_eigenvalue = direction.lambda;
  result.unstable_directions = direction.unstable;
  result.unstable_mode = direction.shape;
  result.growth_rate_predicted = direction.lambda < 0.0 ? predicted_growth_rate(direction.lambda, o.damping)
                                                         : std::numeric_limits<double>::quiet_NaN();

  const Vector q0 = o.perturbation ? Vector(result.start_equilibrium + (*o.perturbation * l) * direction.shape)
                                   : plain_start;
  GeneralizedAlpha stepper(system, o.stepper);
  State state = stepper.initial_state(0.0, q0, Vector::Zero(model.dof()));

  const Vector projector = (direction.scale / l) * (model.mass() * direction.m_normalized);
  const auto make_sample = [&](const State& s) {
    const SimulatedModel::Point end = model.free_end_position(s.q);
    return ChainSample{s.t, total_energy(system, s), end[0], end[1], projector.dot(s.q - result.start_equilibrium)};
  };
  recording::integrate_into(result, stepper, state, o, setup_start, make_sample, progress);

  result.final_mode = shape_mode(model, state.q);
  result.y_free_final = free_end_radius(model, state.q);
  std::vector<double> t, amplitude;
  for (const ChainSample& s : result.samples) {
    t.push_back(s.t);
    amplitude.push_back(s.unstable_amplitude);
  }
  result.fit_lower = std::max(kGrowthFitLower, 5.0 * std::abs(amplitude.front()));
  result.fit_upper = kGrowthFitUpper;
  result.growth_rate_measured = fit_growth_rate(t, amplitude, result.fit_lower, result.fit_upper);
  return result;
}

}  // namespace helicoseir::dynamics
