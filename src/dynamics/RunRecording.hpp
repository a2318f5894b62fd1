#pragma once
// The steps every simulation takes, in the plane (simulate_chain) and in space (simulate_in_space): the model
// and the start forms, then the time integration into the record with its samples, kept configurations,
// statistics and timings. What differs between the two (the linear analysis, the start, the scheme, what a
// sample holds) stays with each.
#include <chrono>
#include <functional>
#include <memory>
#include <utility>

#include "dynamics/Simulation.hpp"

namespace helicoseir::dynamics::recording {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Builds the run's model into `record` and its start forms (record.start_mode, start_equilibrium and the
// free-end radii); returns the shooting shape, the paper's start at rest.
template <class Model, class Sample>
Vector prepare(const ChainSimulationOptions& o, SimulationRecord<Model, Sample>& record) {
  record.model = std::make_shared<const Model>(o.cable, o.elements);
  record.start_mode = o.mode;
  StartForms forms = start_forms(*record.model, o);
  record.start_equilibrium = std::move(forms.equilibrium);
  record.y_free_start_equilibrium = forms.y_free_equilibrium;
  record.y_free_mode1 = forms.y_free_mode1;
  return std::move(forms.shooting);
}

// Integrates a prepared run from `state` to o.duration (integrate_run) into `record`: a sample every
// o.sample_interval made by make_sample(const State&), the configuration of every stride-th of them (the work
// estimate's), the statistics, and the timings: setup from setup_start to now, then the integration alone.
// Returns integrate_run's handover time (NaN without one).
template <class Model, class Sample, class MakeSample>
double integrate_into(SimulationRecord<Model, Sample>& record, GeneralizedAlpha& stepper, State& state,
                    const ChainSimulationOptions& o, Clock::time_point setup_start, const MakeSample& make_sample,
                    const ProgressCallback& progress, long fixed_steps = 0) {
  record.setup_seconds = seconds_since(setup_start);
  const WorkEstimate work = estimate_work(o);
  record.configuration_stride = work.configuration_stride;
  record.samples.reserve(work.samples);
  record.configurations.reserve(work.configurations);
  UniformSampler sampler(0.0, o.sample_interval, [&](const State& s) {
    if (record.samples.size() % work.configuration_stride == 0) record.configurations.push_back({s.t, s.q});
    record.samples.push_back(make_sample(s));
  });
  const Clock::time_point integration_start = Clock::now();
  const RunIntegration run = integrate_run(stepper, state, o, work, std::ref(sampler), progress, fixed_steps);
  record.wall_seconds = seconds_since(integration_start);
  record.stats = run.stats;
  return run.handover_time;
}

}  // namespace helicoseir::dynamics::recording
