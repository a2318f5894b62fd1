#pragma once
// One state of the chain in space, from alpha and a mode to its gyroscopic verdict: the one entry point the
// command line, the Python module and the sweep share.
//
// The relative equilibria are planar, so the statics are the planar ones (ancf::analyze_mode on the plane's
// model, with its start near the branch point and its continuation along the branch where a direct start
// fails); the planar equilibrium is then embedded at z = 0 in the model in space, whose K, M and G give the
// spectrum. Either discretization (ModelFamily.hpp): the ANCF cable or the lumped chain.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ancf/EquilibriumStability.hpp"
#include "gyroscopic/GyroscopicSpectrum.hpp"
#include "lumped/ModelKind.hpp"

namespace helicoseir::gyroscopic {

enum class StateFailure {
  None,
  ModeAbsent,  // mode n does not exist at alpha (alpha <= alpha_n, or below the mesh's alpha_n^h)
  Statics,     // the planar statics (shooting seed or Newton) did not converge
  Spectrum,    // the gyroscopic spectrum failed (spectrum.failure says where)
};

// What a state's counts say about its mesh. Too coarse a mesh shows spurious compression: in curved
// elements the interpolated tension dips below zero, which enters the out-of-plane stiffness directly
// (z has no axial stiffness to hide it) and shows as extra negative out-of-plane directions, a false
// divergence. The continuum has exactly n - 1 in each block for mode n (Sturm-Liouville), and for the
// vertical state as many as there are branches below alpha.
//
// At mode n's branch point (omega = W_n) the rotating-frame frequencies omega - W_(n-m) and W_(n+m) - omega,
// of opposite Krein signature, nearly coincide: d = W_(n+m) + W_(n-m) - 2 W_n > 0 is 3.8e-4 sqrt(g/l) for
// n = 5, m = 1. A discretization whose hanging-chain frequencies W_k^h reverse that order (the lumped chain
// on 400 beads: it lowers the high W_k at second order in 1/N) makes the pair cross on the bent branch, and
// crossing they collide: a flutter window next to alpha_n that the continuum does not have.
enum class StateWarning {
  OutOfPlaneCountMismatch,  // negative_out_of_plane differs from the continuum's count
  InPlaneCountMismatch,     // negative_in_plane differs from it
  PlanarLocking,            // the planar statics flagged locking (ancf::EquilibriumStability)
  FrequencyPairReversed,    // some pair m = 1..n-1 of the discretization has d^h of the other sign than d
};

struct GyroscopicState {
  Status status = Status::Failed;
  StateFailure failure = StateFailure::None;
  std::string detail;                  // for people: the failed solver's message
  double alpha = 0.0;
  int mode = 0;                        // 0: the vertical state
  int elements = 0;                    // of the ANCF cable, or the lumped chain's beads
  lumped::ModelKind model = lumped::ModelKind::Ancf;
  ancf::EquilibriumStability planar;   // the planar statics and their spectrum (y_free, warnings, q in 2D)
  Eigen::VectorXd q;                   // the planar equilibrium in CableModel<3>'s coordinates (z = 0)
  GyroscopicSpectrum spectrum;
  std::vector<StateWarning> warnings;  // of a converged state

  bool converged() const { return status == Status::Converged; }
};

// The continuum's negative stiffness count in each block: n - 1 for mode n, the number of branches born
// below alpha for the vertical state (mode 0).
int continuum_negative_count(int mode, double alpha);
// Whether the discretization `model` on the mesh of `analysis` reverses a frequency pair of `mode` at its
// branch point (StateWarning::FrequencyPairReversed), from its hanging chain's frequencies (the planar
// vertical state at alpha = 0; true as well when that spectrum fails). Always false for modes 0 and 1,
// which have no such pair.
bool frequency_pairs_reversed(const ancf::AnalysisOptions& analysis, int mode, lumped::ModelKind model);
// The warnings of a converged state of `mode` at alpha; pairs_reversed from frequency_pairs_reversed.
std::vector<StateWarning> mesh_warnings(int mode, double alpha, const GyroscopicSpectrum& spectrum,
                                        const ancf::EquilibriumStability& planar, bool pairs_reversed);

// The state of `mode` at alpha on the mesh of `analysis` (elements, stiffnesses, statics options) of the
// discretization `model` with the spectrum of `options`. Failures are in the result; throws InputError for
// invalid options or alpha <= 0.
GyroscopicState analyze_state(const ancf::AnalysisOptions& analysis, double alpha, int mode,
                              const GyroscopicOptions& options, lumped::ModelKind model = lumped::ModelKind::Ancf);

// A planar model's coordinates, in (x, y) pairs, as those of the same chain in space, in (x, y, z)
// triples, with z = 0.
Eigen::VectorXd embedded_in_space(const Eigen::VectorXd& planar);

}  // namespace helicoseir::gyroscopic
