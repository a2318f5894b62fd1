#pragma once
// The gyroscopic verdict along the branches (issue 12): every sampled state's spectrum in space and the
// flutter windows, the intervals of alpha where a quadruple has left the imaginary axis.
//
// How. Each branch is sampled uniformly (the planar statics of ancf::sweep_stability<2>, each point
// continued from its neighbours). Uniform sampling misses windows narrower than its step, and a flutter
// window opens only where two imaginary eigenvalues of opposite Krein signature meet. The test function
// f = (half the gap of the nearest opposite-signature pair, or the lowest frequency)^2 on a stable state
// and -(largest real part)^2 on an unstable one changes sign at every change of verdict, and near a generic
// collision both parts are linear in alpha with the same slope. Between two samples of the same verdict
// the interval is halved, down to half the narrowest window sought, wherever a verdict change may hide:
// between stable samples such a pair has crossed (their difference changed sign: a collision returns
// them to the axis crossed), or, whatever the verdict, f continued linearly from either end with the
// slope of the interval beyond it changes sign before the other end (a pair closing in, which may
// collide and separate in its order; a growth falling toward zero, a stable island). Every change of
// verdict between neighbouring samples is then an edge, located by a safeguarded secant on f: the
// secant converges in a few steps; the bracket is kept throughout and closed to edge_tolerance. The
// growth inside a window is maximized by a parabola through its largest samples. The extra states start
// their statics from the shape interpolated between their neighbours. Completeness is tested against a
// uniform sweep whose step is below the narrowest window (tests/gyroscopic/WindowCompletenessTest.cpp).
//
// Branches run in parallel (one thread per branch at a time, `threads` of them); a branch is computed the
// same way whatever thread runs it, so the results are identical for any thread count.
#include <complex>
#include <string>
#include <vector>

#include "ancf/EquilibriumStability.hpp"
#include "gyroscopic/GyroscopicSpectrum.hpp"
#include "gyroscopic/GyroscopicState.hpp"

namespace helicoseir::gyroscopic {

struct GyroscopicSweepOptions {
  std::vector<int> modes{1, 2, 3, 4, 5};  // 0 = the vertical state
  double alpha_max = 60.0;
  double step = 0.25;                     // uniform sampling in alpha
  double narrowest_window = 0.01;         // refine until windows this wide cannot hide between samples
  double edge_tolerance = 2e-5;           // each edge bracketed to this width (the midpoint reported):
                                          // within 1e-5, and 4e-5 of mesh error on 128 elements
  int threads = 0;                        // 0: std::thread::hardware_concurrency()
  lumped::ModelKind model = lumped::ModelKind::Ancf;  // the discretization (analysis.elements: its beads)
  ancf::AnalysisOptions analysis;         // its 64 elements; the command line and reproduce take 128
                                          // (report::default_elements_in_space), which the edges need
  GyroscopicOptions spectrum;             // eigenvectors are not kept in the samples

  void validate() const;                  // InputError naming the option, its value and the valid range
};

struct GyroscopicSample {
  double alpha = 0.0;
  double y_free = 0.0;                    // the planar equilibrium's free-end radius
  GyroscopicSpectrum spectrum;
  std::vector<StateWarning> warnings;     // mesh_warnings (GyroscopicState.hpp)
};

struct FlutterWindow {
  int mode = 0;
  double alpha_start = 0.0;
  double alpha_end = 0.0;
  double max_growth = 0.0;                // largest real part inside, in sqrt(g/l)
  double alpha_at_max = 0.0;
  double frequency = 0.0;                 // |Im| of the most unstable eigenvalue at alpha_at_max
  bool open_start = false;                // the first state of the branch is already in flutter
  bool open_end = false;                  // still in flutter at alpha_max
};

enum class BranchStatus { Converged, Failed };

struct BranchFailure {
  double alpha = 0.0;
  StateFailure failure = StateFailure::None;
  std::string detail;
};

struct GyroscopicBranch {
  int mode = 0;
  double alpha_start = 0.0;                 // max(alpha_n, the model's alpha_n^h) (0 for the vertical state)
  BranchStatus status = BranchStatus::Converged;  // Failed when any state failed (see failures)
  std::vector<GyroscopicSample> samples;    // ascending alpha: the uniform ones, the refinements, the edges' states
  std::vector<BranchFailure> failures;
  std::vector<FlutterWindow> windows;       // ascending
  int refined_states = 0;                   // states added by the Krein-gap refinement
  int edge_states = 0;                      // states spent locating edges and maxima
};

struct GyroscopicSweep {
  std::vector<GyroscopicBranch> branches;   // in the order of options.modes
  std::vector<FlutterWindow> windows() const;  // every branch's, in that order
};

GyroscopicSweep gyroscopic_sweep(const GyroscopicSweepOptions& options);

}  // namespace helicoseir::gyroscopic
