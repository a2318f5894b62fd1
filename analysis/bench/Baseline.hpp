#pragma once
// Every micro-benchmark reports, besides its time, a ratio to a cheap baseline measured in the same
// process (e.g. a solve in units of one bare shot): on a shared, loaded machine the ratio is much steadier
// than the time, and it says what the operation costs in terms of the work it is built from. Both are
// measured in process CPU time, which other processes on the machine do not inflate.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>

namespace helicoseir::bench {

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Mean CPU seconds per call of `f`: the fastest of three batches of at least `min_seconds` each (the
// fastest is the least disturbed by the rest of the machine).
template <class F>
double seconds_per_call(F&& f, double min_seconds = 0.02) {
  double best = 0.0;
  for (int batch = 0; batch < 3; ++batch) {
    const double start = cpu_seconds();
    long calls = 0;
    double elapsed = 0.0;
    do {
      benchmark::DoNotOptimize(f());
      ++calls;
      elapsed = cpu_seconds() - start;
    } while (elapsed < min_seconds);
    const double per_call = elapsed / static_cast<double>(calls);
    if (batch == 0 || per_call < best) best = per_call;
  }
  return best;
}

// Runs the benchmark loop over `f` and records its mean CPU time per iteration in units of one call of
// `baseline` as the counter `name` (e.g. "shots"). The baseline is timed right before and right after the
// loop and the faster of the two taken, so that both see the machine in the same state: a shared machine
// changes its speed from minute to minute, a baseline timed once at start-up does not follow. Returns the
// mean CPU seconds per iteration.
template <class B, class F>
double run_against_baseline(benchmark::State& state, const char* name, B&& baseline, F&& f) {
  const double before = seconds_per_call(baseline);
  const double start = cpu_seconds();
  for (auto _ : state) benchmark::DoNotOptimize(f());
  const double per_iteration = (cpu_seconds() - start) / static_cast<double>(state.iterations());
  const double after = seconds_per_call(baseline);
  state.counters[name] = per_iteration / std::min(before, after);
  return per_iteration;
}

}  // namespace helicoseir::bench
