#pragma once
// The paper's numerical experiment (section 4): start the rotating chain at a higher equilibrium form,
// integrate the damped rotating-frame dynamics and watch it run away to the first form. Everything the
// run needs is derived here: the start shape from the configuration equation (shooting), the discrete
// equilibria of the start form and of the first form (static Newton), and the start form's most unstable
// direction with its linear growth rate.
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "ancf/CableModel.hpp"
#include "dynamics/Integrator.hpp"

namespace helicoseir::dynamics {

// The paper's experiment is planar: the one place that chooses the dimension of the simulation.
using SimulatedModel = ancf::CableModel<2>;

// Bounds that keep every run finite in time and memory whatever the options. A run needs at least
// duration / control.max_step steps; the whip-like runaway of a high form takes far more (form 3 of the
// paper 19x the minimum, form 5 at alpha = 200 on 128 elements 156x), so the hard cap allows a generous
// rate, and the product with the elements bounds the cost (one step is linear in the elements).
struct WorkLimits {
  long base_steps = 10'000;
  double steps_per_time = 20'000.0;  // per unit of time: a mean step of 5e-5 s in SI
  double max_element_steps = 1e7;    // steps x elements; about a minute at 32 elements on a 2-core machine
  // Chain configurations kept for the trajectory and the figures, counted in nodes (4 coordinates each):
  // 1515 configurations of 32 elements, 24 of 2000; the history samples keep scalars only.
  double max_configuration_nodes = 50'000.0;
  double max_samples = 1e6;  // history samples: duration / sample interval
};

struct ChainSimulationOptions {
  chain::ChainProperties cable;  // consistent units; the time unit follows from them (s in SI)
  shooting::ShootingOptions shooting;  // for the start shapes
  int elements = 32;
  int mode = 2;                 // equilibrium form the run starts from, >= 1
  double damping = 10.0;        // gamma of the Rayleigh force -gamma M e', 1/time
  double duration = 3.0;
  // None: the paper's start, the shooting shape as it is. EPS: the discrete equilibrium of the start form
  // displaced by EPS * l along its most unstable eigenvector scaled to max |y| = 1 (0: exactly the equilibrium).
  std::optional<double> perturbation;
  double sample_interval = 0.01;  // output times
  // Strong high-frequency dissipation and a loose local tolerance on the node positions: the lateral
  // motion is slow and smooth. Tightening the tolerance a hundredfold moves the measured growth rate by
  // 0.2% and the final radius by 1e-7 relative (paper cases, 32 elements).
  GeneralizedAlphaOptions stepper{.rho_infinity = 0.3, .newton_tolerance = 1e-8};
  StepControl control{.initial_step = 1e-4, .max_step = 0.02, .relative_tolerance = 1e-4,
                      .absolute_tolerance = 1e-7};
  WorkLimits limits;
};

// The size of a run, known before it starts.
struct WorkEstimate {
  std::size_t samples = 0;              // sample times 0, dt, 2 dt, ... up to the duration
  long minimal_steps = 0;               // duration / control.max_step, rounded up
  long step_cap = 0;                    // accepted steps after which the run stops (ConvergenceError)
  std::size_t configuration_stride = 1; // the configuration of every k-th sample is kept
  std::size_t configurations = 0;       // configurations kept
  std::size_t max_configurations = 0;   // the limit from limits.max_configuration_nodes
  // The minimal work (minimal_steps x elements) is at most half of limits.max_element_steps: the other
  // half leaves room for the small steps of a runaway before the cap stops it.
  bool affordable = false;
};

struct ChainSample {
  double t = 0.0;
  double energy = 0.0;              // rotating-frame energy, kinetic + potential
  double x_free = 0.0;              // free-end depth below the top
  double y_free = 0.0;              // signed free-end radius
  double unstable_amplitude = 0.0;  // displacement from the start equilibrium along the unstable mode, / l
};

struct ChainConfiguration {
  double t = 0.0;
  Vector q;
};

// What every run records, in the plane (ChainSimulation) and in space (SpatialSimulation).
template <class Model, class Sample>
struct SimulationRecord {
  using ModelType = Model;
  std::vector<Sample> samples;                     // every sample time
  std::vector<ChainConfiguration> configurations;  // every configuration_stride-th sample time
  std::size_t configuration_stride = 1;
  IntegrationStats stats;
  // Timings differ between identical runs: reports keep them apart from the results (timing.json).
  double wall_seconds = 0.0;        // time integration only
  double setup_seconds = 0.0;       // shooting, statics and the linear analysis of the start form
  int start_mode = 0;
  int final_mode = 0;
  double y_free_start_equilibrium = 0.0;  // discrete start form
  double y_free_final = 0.0;
  double y_free_mode1 = 0.0;        // |free-end radius| of the discrete first form
  Vector start_equilibrium;
  // The discretization the run integrated, so that reports draw its configurations without rebuilding it.
  std::shared_ptr<const Model> model;
};

struct ChainSimulation : SimulationRecord<SimulatedModel, ChainSample> {
  double lowest_eigenvalue = 0.0;   // at the discrete start form, 1/time^2
  int unstable_directions = 0;
  double growth_rate_predicted = 0.0;  // NaN when the start form is stable
  double growth_rate_measured = 0.0;   // NaN when the amplitude never traverses the fit window
  double fit_lower = 0.0, fit_upper = 0.0;  // the fit window of abs(unstable_amplitude), / l
  Vector unstable_mode;             // max |y| = 1, free end y >= 0
};

// The paper's experiment for form `mode` (2 or 3): its chain turning at its omega (chain/PaperCases.hpp),
// the paper's damping, the other options at their defaults. InputError for any other form.
ChainSimulationOptions paper_case(int mode);

// Called after every kProgressSteps accepted steps with the time reached and the steps so far.
using ProgressCallback = std::function<void(double t, long steps)>;
inline constexpr long kProgressSteps = 20;

// InputError naming the first option out of range (duration, sample interval, damping, perturbation, the
// minimal work).
void validate(const ChainSimulationOptions& options);

WorkEstimate estimate_work(const ChainSimulationOptions& options);

// The smallest stride, at least `wanted` (rounded; any size, also beyond an integer's range), such that every
// stride-th of `count` items, the first included, number at most `limit` (>= 1).
std::size_t thinning_stride(std::size_t count, double wanted, std::size_t limit);
// How many items of `count` every stride-th keeps, the first included.
std::size_t thinned_count(std::size_t count, std::size_t stride);

// Throws InputError when the mode does not exist at the cable's alpha, ConvergenceError when statics,
// eigen-solver or time integration fail or the run reaches the step cap.
ChainSimulation simulate_chain(const ChainSimulationOptions& options, const ProgressCallback& progress = {});

// Form `mode` of the configuration equation (shooting) at the model's alpha, on the model's nodes (in space:
// in the plane z = 0).
template <ancf::DiscreteChainModel Model>
Vector shooting_shape(const Model& model, int mode, const shooting::ShootingOptions& options = {});
// The discrete relative equilibrium of form `mode`: the shooting shape refined by the static Newton solve.
template <ancf::DiscreteChainModel Model>
Vector discrete_equilibrium(const Model& model, int mode, const shooting::ShootingOptions& options = {});

// What a run starts from: the shooting shape of options.mode, its discrete equilibrium (the static Newton
// solve from it) and the free-end radii of that and of the discrete first form.
struct StartForms {
  Vector shooting;
  Vector equilibrium;
  double y_free_equilibrium = 0.0;
  double y_free_mode1 = 0.0;  // |free-end radius|
};
template <ancf::DiscreteChainModel Model>
StartForms start_forms(const Model& model, const ChainSimulationOptions& options);

// The integration of a run up to options.duration, shared by the planar and the spatial runs: adaptive
// (options.control), or `fixed_steps` equal steps when that is positive; `sample` sees every accepted state;
// ConvergenceError at the work estimate's step cap; `progress` every kProgressSteps steps.
// The fixed steps are the midpoint rule's, for the slow motion near an equilibrium without numerical
// dissipation. Where Newton fails at that step, the motion has left the linear regime for the nonlinear
// whip of a runaway (form 2 at gamma = 0.1 1/s after 61 s, even with the step halved ten times): from the
// last accepted state the run goes on with `stepper`'s system under options.stepper and options.control
// (adaptive, dissipative, as the paper's runs), and handover_time says when.
struct RunIntegration {
  IntegrationStats stats;
  double handover_time = std::numeric_limits<double>::quiet_NaN();  // NaN: no handover
};
RunIntegration integrate_run(GeneralizedAlpha& stepper, State& state, const ChainSimulationOptions& options,
                             const WorkEstimate& work, const Observer& sample, const ProgressCallback& progress,
                             long fixed_steps = 0);

// Fit window of the measured growth rate, as fractions of l: from max(kGrowthFitLower, 5 |a(0)|) to
// kGrowthFitUpper, where the motion is still linear.
inline constexpr double kGrowthFitLower = 1e-4;
inline constexpr double kGrowthFitUpper = 1e-2;

}  // namespace helicoseir::dynamics
