// The paper's simulation of the third form (omega = 20 rad/s, 32 elements, 3 s of damped motion), in
// units of one discrete equilibrium (shooting shape refined by the static Newton solve) of the same cable.
#include "Baseline.hpp"
#include "dynamics/Simulation.hpp"

namespace helicoseir::bench {
namespace {

void BM_PaperSimulation(benchmark::State& state) {
  const dynamics::ChainSimulationOptions options = dynamics::paper_case(3);
  const ancf::CableModel<2> model(options.cable, options.elements);
  const double equilibrium_seconds = seconds_per_call([&] { return dynamics::discrete_equilibrium(model, 3)(0); });
  long steps = 0;
  run_against_baseline(state, "equilibria", equilibrium_seconds, [&] {
    const dynamics::ChainSimulation run = dynamics::simulate_chain(options);
    steps = run.stats.steps;
    return run.final_mode;
  });
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_PaperSimulation)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace helicoseir::bench
