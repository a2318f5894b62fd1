// The paper's simulations (32 elements, E = 1e10 Pa, gamma = 10 1/s), in units of one discrete equilibrium
// (shooting shape refined by the static Newton solve) of the same cable, with the real-time factor.
// BM_PaperSimulation/2 is issue 5's benchmark: form 2 at omega = 12 rad/s, 3 s simulated.
// BM_PaperSimulationInSpace/2 is issue 13's: the same run of the chain in space (CableModel<3>, Coriolis
// forces, LU of the non-symmetric Newton matrix), in units of one discrete equilibrium of the model in space.
#include "Baseline.hpp"
#include "dynamics/Simulation.hpp"
#include "dynamics/SpatialSimulation.hpp"

namespace helicoseir::bench {
namespace {

void BM_PaperSimulation(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  dynamics::ChainSimulationOptions options = dynamics::paper_case(mode);
  options.duration = 3.0;
  const ancf::CableModel<2> model(options.cable, options.elements);
  dynamics::IntegrationStats stats;
  const auto equilibrium = [&] { return dynamics::discrete_equilibrium(model, mode)(0); };
  const double per_run = run_against_baseline(state, "equilibria", equilibrium, [&] {
    const dynamics::ChainSimulation run = dynamics::simulate_chain(options);
    stats = run.stats;
    return run.final_mode;
  });
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["newton_iterations"] = static_cast<double>(stats.newton_iterations);
  state.counters["real_time_factor"] = options.duration / per_run;
}
BENCHMARK(BM_PaperSimulation)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_PaperSimulationInSpace(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  dynamics::SpatialSimulationOptions options;
  options.run = dynamics::paper_case(mode);
  options.run.duration = 3.0;
  options.scheme = dynamics::default_scheme(options.run, options.start);
  const dynamics::SpatialModel model(options.run.cable, options.run.elements);
  dynamics::IntegrationStats stats;
  const auto equilibrium = [&] { return dynamics::discrete_equilibrium(model, mode)(0); };
  const double per_run = run_against_baseline(state, "equilibria", equilibrium, [&] {
    const dynamics::SpatialSimulation run = dynamics::simulate_in_space(options);
    stats = run.stats;
    return run.final_mode;
  });
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["newton_iterations"] = static_cast<double>(stats.newton_iterations);
  state.counters["real_time_factor"] = options.run.duration / per_run;
}
BENCHMARK(BM_PaperSimulationInSpace)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace helicoseir::bench
