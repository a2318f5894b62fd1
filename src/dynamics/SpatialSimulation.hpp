#pragma once
// The chain in space (issue 13): the rotating-frame dynamics of CableModel<3> with the Coriolis forces,
// started at a planar equilibrium form, either at rest as in the paper or displaced out of its plane, to
// see in time what the gyroscopic linearization (gyroscopic/GyroscopicSpectrum.hpp) predicts: a
// gyroscopically stabilized form stays, a flutter grows at the predicted rate, any damping makes a form with
// negative stiffness drift away (Kelvin-Tait-Chetaev).
//
// Two schemes. Weakly damped and undamped runs use the implicit midpoint rule (generalized-alpha at
// rho_infinity = 1 is exactly that: alpha_m = alpha_f = 1/2) at a fixed step: it is symplectic, so it adds
// no numerical dissipation, which is a damping too and would destabilize a gyroscopically stabilized state
// over long times (Kelvin-Tait-Chetaev), and its energy error stays bounded, which a varying step would
// spoil (measured on form 2 at omega = 12 rad/s over 40 s: adaptive steps drift by 8e-8 of |E|, the fixed
// step by 9e-12). The paper's strongly damped runs keep the planar runs' adaptive, dissipative stepper,
// which removes the unresolved axial vibrations of the stiff chain and takes small steps in the runaway.
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "ancf/CableModel.hpp"
#include "dynamics/Simulation.hpp"

namespace helicoseir::dynamics {

using SpatialModel = ancf::CableModel<3>;

// Eigenvalues of the gyroscopic spectrum listed (and offered as starts).
inline constexpr int kListedEigenvalues = 12;

enum class SpatialStart {
  Rest,        // the paper's start: the form's shooting shape at rest (in the plane z = 0)
  OutOfPlane,  // the discrete equilibrium displaced along its lowest out-of-plane stiffness mode
  Eigenvector, // ... along the real part of an eigenvector of the gyroscopic problem (with the run's damping)
};

enum class Scheme {
  Midpoint,          // fixed step midpoint_step, no numerical dissipation
  GeneralizedAlpha,  // run.stepper with run.control's adaptive step, as in the plane
};

struct SpatialSimulationOptions {
  // The chain, mesh, form, damping, duration, sampling, step control and limits, as in the plane;
  // run.perturbation is EPS of the displaced starts (ignored by SpatialStart::Rest).
  ChainSimulationOptions run;
  SpatialStart start = SpatialStart::Rest;
  // SpatialStart::Eigenvector: the K-th listed eigenvalue of the gyroscopic spectrum (one of each conjugate
  // pair, smallest modulus first), 1 to kListedEigenvalues. Every displaced start is scaled to a
  // mass-weighted RMS of run.perturbation * l (x^T M x = EPS^2 l^2 * mass).
  int eigenvector = 1;
  Scheme scheme = Scheme::Midpoint;  // default_scheme(run) chooses by the damping
  // The midpoint rule's fixed step is run.sample_interval / midpoint_steps_per_sample, so that every sample
  // is a step's end and no interpolation enters the sampled energy (0.01 s for the CLI: 69 steps per period
  // of the flutter at alpha = 20, 2.89 sqrt(g/l)). The last step ends at run.duration.
  int midpoint_steps_per_sample = 1;
  GeneralizedAlphaOptions midpoint{.rho_infinity = 1.0, .max_newton_iterations = 20, .newton_tolerance = 1e-10};
};

// Midpoint for a start at the discrete equilibrium (displaced) below a damping of sqrt(g/l) (the lateral
// motion's time scale, 3.1 1/s for the paper's chain), where a numerical dissipation would be comparable with
// the physical one; generalized-alpha above it, and for the start at rest in the shooting shape, which is no
// discrete equilibrium: its strain mismatch starts axial vibrations far beyond the step that only a
// dissipative scheme removes (the midpoint rule's Newton diverges within 0.06 s from it, 32 elements).
Scheme default_scheme(const ChainSimulationOptions& run, SpatialStart start);

struct SpatialSample {
  double t = 0.0;
  double energy = 0.0;    // rotating-frame energy (Jacobi integral): kinetic + potential_energy
  double x_free = 0.0;    // free end: depth below the top
  double y_free = 0.0;    // in the plane of the start form
  double z_free = 0.0;    // out of that plane
  // Distance of the chain from the start form's orbit under the rotation about the axis (the nearest
  // rotated copy of the equilibrium), mass-weighted RMS over the chain, / l.
  double distance = 0.0;
};

// The linear verdict at the start form, from the gyroscopic spectrum with the run's damping (1/time).
struct SpatialPrediction {
  int unstable_count = 0;         // eigenvalues with positive real part, symmetry excluded
  double growth_rate = 0.0;       // Re of the most unstable eigenvalue; 0 when stable
  double frequency = 0.0;         // its |Im|: 0 for a divergence or a stable state
  double slowest_frequency = 0.0; // smallest |Im| of the undamped listing (sets the slowest period)
  int negative_stiffness = 0;     // in and out of plane, the symmetry excluded
};

// y_free_final is the free end's distance from the axis at the end, final_mode counted in the plane through
// the axis and the free end.
struct SpatialSimulation : SimulationRecord<SpatialModel, SpatialSample> {
  Scheme scheme = Scheme::Midpoint;  // the scheme used
  // When a midpoint run handed over to generalized-alpha at the nonlinear runaway (integrate_run); NaN:
  // it did not. The energy drift is measured before it.
  double handover_time = std::numeric_limits<double>::quiet_NaN();
  double max_out_of_plane = 0.0;     // largest |z| of the free end over the samples
  double initial_distance = 0.0;     // distance of the start from the equilibrium orbit, / l
  double max_distance = 0.0;         // largest distance over the samples, / l
  double energy_drift = 0.0;         // max |E(t) - E(0)| / |E(0)| over the samples; NaN when damped
  double perturbation_energy = 0.0;  // E(0) - V(equilibrium): the energy put in by the displacement
  SpatialPrediction prediction;
  double growth_rate_predicted = 0.0;  // prediction.growth_rate, NaN when the start form is stable
  double growth_rate_measured = 0.0;   // NaN when the distance never traverses the fit window
  double fit_lower = 0.0, fit_upper = 0.0;  // the fit window of the distance, / l
};

// InputError naming the first option out of range (those of the planar run, and a zero EPS for a displaced
// start); ConvergenceError when statics, spectra or the time integration fail or the step cap is reached.
SpatialSimulation simulate_in_space(const SpatialSimulationOptions& options, const ProgressCallback& progress = {});

// The distance (mass-weighted RMS, in the model's length unit) of q from the orbit of the planar
// equilibrium q_eq under the rotation about the axis: min over phi of |R(phi) q - q_eq|_M / sqrt(mass),
// in closed form because M commutes with the rotation.
double orbit_distance(const SpatialModel& model, const Vector& q, const Vector& q_eq);
// q turned about the axis so that its free end lies in the half plane z = 0, y >= 0.
Vector free_end_aligned(const SpatialModel& model, const Vector& q);

// Exponential rate of an oscillating amplitude from its envelope: fit_growth_rate on the local maxima of
// |a| (a flutter's distance swings twice per period); on all samples when it has fewer than 5 of them in
// the window (a divergence grows monotonically).
double fit_envelope_growth_rate(const std::vector<double>& t, const std::vector<double>& amplitude, double lower,
                                double upper);

}  // namespace helicoseir::dynamics
