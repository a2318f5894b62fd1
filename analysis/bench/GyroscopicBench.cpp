// The chain in space (issue 12) at the paper's third form on the default mesh in space (128 elements,
// report::default_elements_in_space): one state (planar statics, embedding, gyroscopic spectrum) and its
// spectrum alone, in units of one planar state on the planar default (64 elements: analyze_mode<2>,
// shooting, statics and the planar eigen-solve); and the window map, modes 1-5 to alpha = 60 with every
// edge to 1e-4, in units of one state in space, with its wall-clock time (the branches run on every core,
// so CPU time is the sum over the threads).
#include <chrono>

#include "PaperCase.hpp"
#include "ancf/StabilitySweep.hpp"
#include "gyroscopic/GyroscopicSweep.hpp"
#include "report/StabilityReport.hpp"

namespace helicoseir::bench {
namespace {

ancf::AnalysisOptions in_space() {
  ancf::AnalysisOptions a;
  a.elements = report::default_elements_in_space(kAlpha);
  return a;
}

double one_planar_state() { return ancf::analyze_mode<2>(kAlpha, kMode, ancf::AnalysisOptions{}).y_free; }

double one_state_in_space() {
  return gyroscopic::analyze_state(in_space(), kAlpha, kMode, {}).spectrum.max_real_part;
}

void BM_GyroscopicState(benchmark::State& state) {
  run_against_baseline(state, "planar_states", one_planar_state, one_state_in_space);
}
BENCHMARK(BM_GyroscopicState)->Unit(benchmark::kMillisecond);

void BM_GyroscopicSpectrum(benchmark::State& state) {
  static const gyroscopic::GyroscopicState s = gyroscopic::analyze_state(in_space(), kAlpha, kMode, {});
  static const ancf::CableModel<3> model = ancf::make_model<3>(kAlpha, in_space());
  run_against_baseline(state, "planar_states", one_planar_state,
                       [] { return gyroscopic::gyroscopic_spectrum(model, s.q, {}).max_real_part; });
}
BENCHMARK(BM_GyroscopicSpectrum)->Unit(benchmark::kMillisecond);

void BM_WindowMap(benchmark::State& state) {
  gyroscopic::GyroscopicSweepOptions options;  // modes 1-5 to alpha 60, edges to 1e-4, every core
  options.analysis = in_space();
  double wall = 0.0;
  std::size_t windows = 0;
  run_against_baseline(state, "states", one_state_in_space, [&] {
    const auto start = std::chrono::steady_clock::now();
    windows = gyroscopic::gyroscopic_sweep(options).windows().size();
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return windows;
  });
  state.counters["wall_seconds"] = wall;
  state.counters["windows"] = static_cast<double>(windows);
}
BENCHMARK(BM_WindowMap)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace helicoseir::bench
