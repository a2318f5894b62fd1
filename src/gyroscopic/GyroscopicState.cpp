#include "gyroscopic/GyroscopicState.hpp"

#include <algorithm>
#include <cmath>

#include "ancf/StabilitySweep.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "gyroscopic/ModelFamily.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::gyroscopic {

namespace {

GyroscopicState& failed(GyroscopicState& state, StateFailure why, std::string detail) {
  state.failure = why;
  state.detail = std::move(detail);
  return state;
}

// The statics on the family's planar model, then the spectrum on its model in space.
template <class Family>
GyroscopicState& analyze_on(GyroscopicState& state, const ancf::AnalysisOptions& analysis,
                            const GyroscopicOptions& options) {
  const double alpha = state.alpha;
  try {
    const auto planar = make_family_model<typename Family::Planar>(alpha, analysis);
    state.planar = ancf::analyze_mode(planar, alpha, state.mode, analysis);
  } catch (const ancf::DiscreteModeAbsent& e) {
    return failed(state, StateFailure::ModeAbsent, e.what());
  } catch (const ConvergenceError& e) {
    return failed(state, StateFailure::Statics, e.what());
  }
  state.q = embedded_in_space(state.planar.q);
  // On the mesh the statics ended on: analysis.refine_mesh_for_shape may have refined it.
  ancf::AnalysisOptions in_space = analysis;
  in_space.elements = state.elements = state.planar.elements;
  const auto model = make_family_model<typename Family::Spatial>(alpha, in_space);
  state.spectrum = gyroscopic_spectrum(model, state.q, options);
  if (!state.spectrum.converged()) return failed(state, StateFailure::Spectrum, state.spectrum.detail);
  state.status = Status::Converged;
  state.warnings = mesh_warnings(state.mode, alpha, state.spectrum, state.planar,
                                 frequency_pairs_reversed(in_space, state.mode, state.model));
  return state;
}

// The hanging chain's lowest `count` frequencies W_k^h (sqrt(g/l)) on the family's planar model.
template <class Family>
std::vector<double> hanging_frequencies(const ancf::AnalysisOptions& analysis, int count) {
  ancf::AnalysisOptions hanging = analysis;
  hanging.stability.eigenvalues = std::max(hanging.stability.eigenvalues, count);
  const auto model = make_family_model<typename Family::Planar>(0.0, hanging);
  const ancf::ModalResult modes = ancf::analyze_vertical(model, hanging).modal;
  if (static_cast<int>(modes.eigenvalues.size()) < count) throw ConvergenceError("the hanging chain's spectrum is short");
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(std::sqrt(std::max(modes.eigenvalues[static_cast<std::size_t>(k)], 0.0)));
  return w;
}

}  // namespace

int continuum_negative_count(int mode, double alpha) {
  return mode > 0 ? mode - 1 : shooting::ContinuumReference().modes_at(alpha);
}

bool frequency_pairs_reversed(const ancf::AnalysisOptions& analysis, int mode, lumped::ModelKind model) {
  if (mode < 2) return false;
  std::vector<double> discrete;
  try {
    discrete = with_model_family(model, [&](auto family) { return hanging_frequencies<decltype(family)>(analysis, 2 * mode - 1); });
  } catch (const ConvergenceError&) {
    return true;  // the order cannot be checked: warned as if reversed rather than passed silently
  }
  const shooting::ContinuumReference continuum;
  const auto w = [&](int k) { return std::sqrt(continuum.critical_alpha(k)); };  // alpha_k = W_k^2
  const auto wh = [&](int k) { return discrete[static_cast<std::size_t>(k - 1)]; };
  for (int m = 1; m < mode; ++m) {
    const double d = w(mode + m) + w(mode - m) - 2.0 * w(mode);
    const double dh = wh(mode + m) + wh(mode - m) - 2.0 * wh(mode);
    if ((d > 0.0) != (dh > 0.0)) return true;
  }
  return false;
}

std::vector<StateWarning> mesh_warnings(int mode, double alpha, const GyroscopicSpectrum& spectrum,
                                        const ancf::EquilibriumStability& planar, bool pairs_reversed) {
  const int expected = continuum_negative_count(mode, alpha);
  std::vector<StateWarning> out;
  if (spectrum.negative_out_of_plane != expected) out.push_back(StateWarning::OutOfPlaneCountMismatch);
  if (spectrum.negative_in_plane != expected) out.push_back(StateWarning::InPlaneCountMismatch);
  if (planar.locking_suspected) out.push_back(StateWarning::PlanarLocking);
  if (pairs_reversed) out.push_back(StateWarning::FrequencyPairReversed);
  return out;
}

Eigen::VectorXd embedded_in_space(const Eigen::VectorXd& planar) {
  const Eigen::Index points = planar.size() / 2;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 * points);
  for (Eigen::Index i = 0; i < points; ++i) q.segment<2>(3 * i) = planar.segment<2>(2 * i);
  return q;
}

GyroscopicState analyze_state(const ancf::AnalysisOptions& analysis, double alpha, int mode,
                              const GyroscopicOptions& options, lumped::ModelKind model) {
  analysis.validate();
  options.validate();
  if (!(alpha > 0.0)) throw InputError("alpha = " + format_number(alpha) + " is out of range: use alpha > 0");
  if (mode < 0) throw InputError("mode = " + std::to_string(mode) + " is out of range: use 0 (vertical) or n >= 1");
  GyroscopicState state;
  state.alpha = alpha;
  state.mode = mode;
  state.elements = analysis.elements;
  state.model = model;
  if (mode > 0 && !shooting::ContinuumReference().mode_exists(mode, alpha)) {
    return failed(state, StateFailure::ModeAbsent,
                  "mode " + std::to_string(mode) + " does not exist at alpha = " + format_number(alpha));
  }
  return with_model_family(model, [&](auto family) -> GyroscopicState {
    return analyze_on<decltype(family)>(state, analysis, options);
  });
}

}  // namespace helicoseir::gyroscopic
