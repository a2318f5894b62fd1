#include "dynamics/SpatialSimulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ancf/ModalStability.hpp"
#include "ancf/StaticSolver.hpp"
#include "common/Errors.hpp"
#include "dynamics/RotatingChain.hpp"
#include "dynamics/RunRecording.hpp"
#include "gyroscopic/GyroscopicSpectrum.hpp"

namespace helicoseir::dynamics {

namespace {

double total_mass(const SpatialModel& model) { return model.chain().density * model.chain().length; }

// R(phi) q = q + (1 - cos phi) J J q + sin phi J q with J the rotation generator (linear in q).
Vector rotated(const SpatialModel& model, const Vector& q, double phi) {
  const Vector jq = model.rotation_generator(q);
  return q + (1.0 - std::cos(phi)) * model.rotation_generator(jq) + std::sin(phi) * jq;
}

// The selection of the out-of-plane (z) coordinates, found through the generator ((y, z) -> (-z, y) turns
// a vector of ones into +1 exactly on the z coordinates), so that no coordinate layout is written out here.
SparseMatrix out_of_plane_selection(const SpatialModel& model) {
  const Vector turned = model.rotation_generator(Vector::Ones(model.dof()));
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < model.dof(); ++i) {
    if (turned(i) > 0.0) entries.emplace_back(i, static_cast<int>(entries.size()), 1.0);
  }
  SparseMatrix s(model.dof(), static_cast<Eigen::Index>(entries.size()));
  s.setFromTriplets(entries.begin(), entries.end());
  return s;
}

// x M-orthogonalized against the rotation symmetry g = J q_eq and scaled to a mass-weighted RMS of 1
// (x^T M x = mass), with a non-negative free-end z so that the sign means the same on every mesh.
Vector normalized_direction(const SpatialModel& model, const Vector& q_eq, Vector x) {
  const SparseMatrix& m = model.mass();
  const Vector g = model.rotation_generator(q_eq);
  const double gg = g.dot(m * g);
  if (gg > 0.0) x -= (x.dot(m * g) / gg) * g;
  x *= std::sqrt(total_mass(model) / x.dot(m * x));
  if (model.free_end_position(x)[2] < 0.0) x = -x;
  return x;
}

// The lowest mode of the out-of-plane stiffness block that is not the rotation symmetry g = J q_eq.
Vector out_of_plane_direction(const SpatialModel& model, const Vector& q_eq) {
  const SparseMatrix s = out_of_plane_selection(model);
  const SparseMatrix& m = model.mass();
  const SparseMatrix k_zz = SparseMatrix(s.transpose() * model.tangent_stiffness(q_eq) * s);
  const SparseMatrix m_zz = SparseMatrix(s.transpose() * m * s);
  const auto& p = model.chain();
  const ancf::ModalResult modal =
      ancf::modal_analysis(k_zz, m_zz, -(p.omega * p.omega + p.gravity / p.length), {.eigenvalues = 4});
  const Vector g = model.rotation_generator(q_eq);
  const Vector mg = m * g;
  const double g_norm = std::sqrt(g.dot(mg));
  for (Eigen::Index c = 0; c < modal.eigenvectors.cols(); ++c) {
    Vector x = s * modal.eigenvectors.col(c);  // M-normalized
    // The symmetry itself (mode 1's lowest out-of-plane mode) is no perturbation.
    if (g_norm > 0.0 && std::abs(x.dot(mg)) > 0.9 * g_norm) continue;
    return normalized_direction(model, q_eq, std::move(x));
  }
  throw ConvergenceError("the out-of-plane stiffness modes of the start form are all along its rotation");
}

struct Linearization {
  SpatialPrediction prediction;
  Eigen::MatrixXcd eigenvectors;  // of the listed eigenvalues, with the run's damping
};

SpatialPrediction summarize(const gyroscopic::GyroscopicSpectrum& damped, const gyroscopic::GyroscopicSpectrum& undamped);

Linearization linearize(const SpatialModel& model, const Vector& q_eq, double damping, bool eigenvectors) {
  gyroscopic::GyroscopicOptions options;
  options.damping = damping;
  options.eigenvalues = kListedEigenvalues;
  options.eigenvectors = eigenvectors;
  gyroscopic::GyroscopicSpectrum damped = gyroscopic::gyroscopic_spectrum(model, q_eq, options);
  options.damping = 0.0;
  options.eigenvectors = false;
  const gyroscopic::GyroscopicSpectrum undamped =
      damping == 0.0 ? damped : gyroscopic::gyroscopic_spectrum(model, q_eq, options);
  return {summarize(damped, undamped), std::move(damped.eigenvectors)};
}

// The real part of the k-th (1-based) listed eigenvector.
Vector eigenvector_direction(const SpatialModel& model, const Vector& q_eq, const Eigen::MatrixXcd& vectors, int k) {
  if (k < 1 || k > vectors.cols()) {
    throw InputError("eigenvector = " + std::to_string(k) + " is out of range: 1 to " + std::to_string(vectors.cols()) +
                     " (the listed eigenvalues of the gyroscopic spectrum)");
  }
  return normalized_direction(model, q_eq, vectors.col(k - 1).real());
}

SpatialPrediction summarize(const gyroscopic::GyroscopicSpectrum& damped, const gyroscopic::GyroscopicSpectrum& undamped) {
  SpatialPrediction p;
  if (!damped.converged() || !undamped.converged()) {
    throw ConvergenceError("the gyroscopic spectrum of the start form failed: " + damped.detail + undamped.detail);
  }
  p.unstable_count = damped.unstable_count;
  p.growth_rate = damped.growth_rate;
  p.frequency = damped.frequency;
  p.negative_stiffness = damped.negative_stiffness();
  p.slowest_frequency = std::numeric_limits<double>::infinity();
  for (const auto& lambda : undamped.eigenvalues) {
    if (std::abs(lambda.imag()) > 0.0) p.slowest_frequency = std::min(p.slowest_frequency, std::abs(lambda.imag()));
  }
  return p;
}

double time_unit(const chain::ChainProperties& c) { return std::sqrt(c.length / c.gravity); }

long midpoint_steps(const SpatialSimulationOptions& o) {
  const double h = o.run.sample_interval / o.midpoint_steps_per_sample;
  return std::max(1L, static_cast<long>(std::ceil(o.run.duration / h - 1e-9)));
}

void validate_space(const SpatialSimulationOptions& o) {
  validate(o.run);
  if (o.start == SpatialStart::Eigenvector && (o.eigenvector < 1 || o.eigenvector > kListedEigenvalues)) {
    throw InputError("eigenvector = " + std::to_string(o.eigenvector) + " is out of range: 1 to " +
                     std::to_string(kListedEigenvalues));
  }
  if (o.midpoint_steps_per_sample < 1 || o.midpoint_steps_per_sample > 1000) {
    throw InputError("midpoint steps per sample = " + std::to_string(o.midpoint_steps_per_sample) +
                     " is out of range: 1 to 1000");
  }
  if (o.start != SpatialStart::Rest && !o.run.perturbation) {
    throw InputError("no perturbation with a displaced start in space: give EPS (|EPS| <= 0.5; 0: the equilibrium)");
  }
}

}  // namespace

Scheme default_scheme(const ChainSimulationOptions& run, SpatialStart start) {
  const bool weak = run.damping < 1.0 / time_unit(run.cable);
  return weak && start != SpatialStart::Rest ? Scheme::Midpoint : Scheme::GeneralizedAlpha;
}

double orbit_distance(const SpatialModel& model, const Vector& q, const Vector& q_eq) {
  const Vector m_eq = model.mass() * q_eq;
  const Vector jq = model.rotation_generator(q);
  const Vector jjq = model.rotation_generator(jq);
  // <R(-phi) q, q_eq>_M = const + A cos phi + B sin phi, largest at phi = atan2(B, A).
  const double phi = std::atan2(-jq.dot(m_eq), -jjq.dot(m_eq));
  const Vector d = rotated(model, q, -phi) - q_eq;
  return std::sqrt(std::max(0.0, d.dot(model.mass() * d)) / total_mass(model));
}

Vector free_end_aligned(const SpatialModel& model, const Vector& q) {
  const SpatialModel::Point end = model.free_end_position(q);
  return rotated(model, q, -std::atan2(end[2], end[1]));
}

double fit_envelope_growth_rate(const std::vector<double>& t, const std::vector<double>& amplitude, double lower,
                                double upper) {
  std::vector<double> peak_t, peaks;
  for (std::size_t k = 1; k + 1 < amplitude.size() && k < t.size(); ++k) {
    const double a = std::abs(amplitude[k]);
    if (a > upper) break;
    if (a >= std::abs(amplitude[k - 1]) && a > std::abs(amplitude[k + 1]) && a >= lower) {
      peak_t.push_back(t[k]);
      peaks.push_back(a);
    }
  }
  return peaks.size() >= 5 ? fit_growth_rate(peak_t, peaks, lower, upper) : fit_growth_rate(t, amplitude, lower, upper);
}

SpatialSimulation simulate_in_space(const SpatialSimulationOptions& options, const ProgressCallback& progress) {
  validate_space(options);
  const ChainSimulationOptions& o = options.run;
  const recording::Clock::time_point setup_start = recording::Clock::now();
  SpatialSimulation result;
  const Vector plain_start = recording::prepare(o, result);
  const SpatialModel& model = *result.model;
  const RotatingChain<SpatialModel> system(model, o.damping);
  const double l = o.cable.length;
  const Vector& q_eq = result.start_equilibrium;

  const Linearization linear = linearize(model, q_eq, o.damping, options.start == SpatialStart::Eigenvector);
  result.prediction = linear.prediction;
  result.growth_rate_predicted = result.prediction.growth_rate > 0.0 ? result.prediction.growth_rate
                                                                     : std::numeric_limits<double>::quiet_NaN();

  const auto direction = [&] {
    return options.start == SpatialStart::OutOfPlane
               ? out_of_plane_direction(model, q_eq)
               : eigenvector_direction(model, q_eq, linear.eigenvectors, options.eigenvector);
  };
  const Vector q0 = options.start == SpatialStart::Rest ? plain_start : Vector(q_eq + (*o.perturbation * l) * direction());
  const bool midpoint = options.scheme == Scheme::Midpoint;
  result.scheme = options.scheme;
  GeneralizedAlpha stepper(system, midpoint ? options.midpoint : o.stepper);
  State state = stepper.initial_state(0.0, q0, Vector::Zero(model.dof()));
  const double e0 = total_energy(system, state);
  result.perturbation_energy = e0 - model.potential_energy(q_eq);

  const auto make_sample = [&](const State& s) {
    const SpatialModel::Point end = model.free_end_position(s.q);
    return SpatialSample{s.t, total_energy(system, s), end[0], end[1], end[2], orbit_distance(model, s.q, q_eq) / l};
  };
  result.handover_time = recording::integrate_into(result, stepper, state, o, setup_start, make_sample, progress,
                                                   midpoint ? midpoint_steps(options) : 0);

  const Vector aligned = free_end_aligned(model, state.q);
  result.final_mode = shape_mode(model, aligned);
  result.y_free_final = free_end_radius(model, aligned);
  std::vector<double> t, distance;
  for (const SpatialSample& s : result.samples) {
    t.push_back(s.t);
    distance.push_back(s.distance);
    result.max_out_of_plane = std::max(result.max_out_of_plane, std::abs(s.z_free));
    result.max_distance = std::max(result.max_distance, s.distance);
    // The dissipative scheme after a handover removes energy by design too.
    if (!(s.t > result.handover_time)) result.energy_drift = std::max(result.energy_drift, std::abs(s.energy - e0));
  }
  // Damping removes energy by design: the drift is a check of the undamped runs only.
  result.energy_drift = o.damping == 0.0 ? result.energy_drift / std::abs(e0) : std::numeric_limits<double>::quiet_NaN();
  result.initial_distance = distance.front();
  result.fit_lower = std::max(kGrowthFitLower, 5.0 * result.initial_distance);
  result.fit_upper = kGrowthFitUpper;
  result.growth_rate_measured = fit_envelope_growth_rate(t, distance, result.fit_lower, result.fit_upper);
  return result;
}

}  // namespace helicoseir::dynamics
