#pragma once
// The paper's numerical experiment (section 4): start the rotating chain at a higher equilibrium form,
// integrate the damped rotating-frame dynamics and watch it run away to the first form. Everything the
// run needs is derived here: the start shape from the configuration equation (shooting), the discrete
// equilibria of the start form and of the first form (static Newton), and the start form's most unstable
// direction with its linear growth rate.
#include <functional>
#include <vector>

#include "ancf/CableModel.hpp"
#include "dynamics/Integrator.hpp"

namespace helicoseir::dynamics {

struct ChainSimulationOptions {
  ancf::CableParameters cable;  // consistent units; the time unit follows from them (s in SI)
  int elements = 32;
  int mode = 2;                 // equilibrium form the run starts from, >= 1
  double damping = 10.0;        // gamma of the Rayleigh force -gamma M e', 1/time
  double duration = 3.0;
  // 0: the paper's start, the shooting shape as it is. Otherwise the discrete equilibrium of the start
  // form displaced by perturbation * l along its most unstable eigenvector scaled to max |y| = 1.
  double perturbation = 0.0;
  double sample_interval = 0.01;  // output times
  // Strong high-frequency dissipation and a loose local tolerance on the node positions: the lateral
  // motion is slow and smooth. Tightening the tolerance a hundredfold moves the measured growth rate by
  // 0.2% and the final radius by 1e-7 relative (paper cases, 32 elements).
  GeneralizedAlphaOptions stepper{.rho_infinity = 0.3, .newton_tolerance = 1e-8};
  StepControl control{.initial_step = 1e-4, .max_step = 0.02, .relative_tolerance = 1e-4,
                      .absolute_tolerance = 1e-7};
};

struct ChainSample {
  double t = 0.0;
  Vector q;
  double energy = 0.0;              // rotating-frame energy, kinetic + potential
  double y_free = 0.0;              // signed free-end radius
  double unstable_amplitude = 0.0;  // displacement from the start equilibrium along the unstable mode, / l
};

struct ChainSimulation {
  std::vector<ChainSample> samples;
  IntegrationStats stats;
  double wall_seconds = 0.0;        // time integration only
  double setup_seconds = 0.0;       // shooting, statics and eigen-solve
  int start_mode = 0;
  int final_mode = 0;
  double y_free_start_equilibrium = 0.0;  // discrete start form
  double y_free_final = 0.0;
  double y_free_mode1 = 0.0;        // |free-end radius| of the discrete first form
  double lowest_eigenvalue = 0.0;   // at the discrete start form, 1/time^2
  int unstable_directions = 0;
  double growth_rate_predicted = 0.0;  // NaN when the start form is stable
  double growth_rate_measured = 0.0;   // NaN when the amplitude never traverses the fit window
  Vector start_equilibrium;
  Vector unstable_mode;             // max |y| = 1, free end y >= 0
};

// The paper's chain (section 4): l = 1 m, g = 9.81 m/s^2, E = 1e10 Pa, gamma = 10 1/s. The paper leaves
// density and cross-section open; we take steel, rho = 7850 kg/m^3, and A = 1e-5 m^2, so mu = 0.0785 kg/m,
// EA = 1e5 N and EA / (mu g l) = E / (rho g l) = 1.30e5 (independent of A). Form 2 turns at omega = 12 rad/s
// (alpha = 14.7), form 3 at omega = 20 rad/s (alpha = 40.8); other forms at the given omega.
ancf::CableParameters paper_chain(double omega);
ChainSimulationOptions paper_case(int mode);

using ProgressCallback = std::function<void(double t)>;

// InputError naming the first option out of range (duration, sample interval, damping, perturbation).
void validate(const ChainSimulationOptions& options);

// Throws InputError when the mode does not exist at the cable's alpha, ConvergenceError when statics,
// eigen-solver or time integration fail.
ChainSimulation simulate_chain(const ChainSimulationOptions& options, const ProgressCallback& progress = {});

// Form `mode` of the configuration equation (shooting) at the model's alpha, on the model's nodes.
Vector shooting_shape(const ancf::CableModel<2>& model, int mode);
// The discrete relative equilibrium of form `mode`: the shooting shape refined by the static Newton solve.
Vector discrete_equilibrium(const ancf::CableModel<2>& model, int mode);

// Fit window of the measured growth rate, as fractions of l: from max(kGrowthFitLower, 5 |a(0)|) to
// kGrowthFitUpper, where the motion is still linear.
inline constexpr double kGrowthFitLower = 1e-4;
inline constexpr double kGrowthFitUpper = 1e-2;

}  // namespace helicoseir::dynamics
