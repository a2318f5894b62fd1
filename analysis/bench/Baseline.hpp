#pragma once
// Every micro-benchmark reports, besides its time, a ratio to a cheap baseline measured in the same
// process (e.g. a solve in units of one bare shot): on a shared, loaded machine the ratio is much steadier
// than the time, and it says what the operation costs in terms of the work it is built from. Both are
// measured in process CPU time, which other processes on the machine do not inflate.
#include <benchmark/benchmark.h>

#include <ctime>

namespace helicoseir::bench {

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Mean CPU seconds per call of `f` over at least `min_seconds` of calls.
template <class F>
double seconds_per_call(F&& f, double min_seconds = 0.05) {
  const double start = cpu_seconds();
  long calls = 0;
  double elapsed = 0.0;
  do {
    benchmark::DoNotOptimize(f());
    ++calls;
    elapsed = cpu_seconds() - start;
  } while (elapsed < min_seconds);
  return elapsed / static_cast<double>(calls);
}

// Runs the benchmark loop over `f` and records the mean CPU time per iteration in units of `baseline_seconds`
// as the counter `name` (e.g. "shots").
template <class F>
void run_against_baseline(benchmark::State& state, const char* name, double baseline_seconds, F&& f) {
  const double start = cpu_seconds();
  for (auto _ : state) benchmark::DoNotOptimize(f());
  const double elapsed = cpu_seconds() - start;
  state.counters[name] = elapsed / static_cast<double>(state.iterations()) / baseline_seconds;
}

}  // namespace helicoseir::bench
