// The shooting solver, in units of one bare shot.
#include "PaperCase.hpp"

namespace helicoseir::bench {
namespace {

void BM_Shoot(benchmark::State& state) { run_against_baseline(state, "shots", one_shot, one_shot); }
BENCHMARK(BM_Shoot);

// From scratch: bisection on the node count over the free-end radius, then safeguarded Newton.
void BM_Solve(benchmark::State& state) {
  run_against_baseline(state, "shots", one_shot, [] { return solver().solve(kAlpha, kMode, 2).tau_free; });
}
BENCHMARK(BM_Solve);

// Newton from 1% off, as the continuation's labelled points are refined.
void BM_Refine(benchmark::State& state) {
  run_against_baseline(state, "shots", one_shot,
                       [] { return solver().refine(kAlpha, 1.01 * third_form().tau_free, 2).tau_free; });
}
BENCHMARK(BM_Refine);

}  // namespace
}  // namespace helicoseir::bench
