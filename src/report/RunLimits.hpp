#pragma once
// The checks `simulate` makes of a run before it starts, with messages in the command line's option names,
// shared by the command line and the Python module's simulate(): the chain's stiffness ratio and the
// run's minimal work (dynamics::estimate_work), each refused with what would be accepted.
#include "chain/ChainProperties.hpp"
#include "dynamics/Simulation.hpp"

namespace helicoseir::report {

// EA / (mu g l): below 10 the chain stretches by more than a tenth; above 1e9 the static Newton solve
// stalls in round-off (1.3e10 failed) and the step shrinks (1.3e16 took 2 million steps per second).
inline constexpr double kMinStiffnessRatio = 10.0, kMaxStiffnessRatio = 1e9;
inline constexpr const char* kStiffnessRatioRange = "10 to 1e9";

// InputError naming --ea and --density unless the cable's EA / (mu g l) lies in the range above.
void check_stiffness(const chain::ChainProperties& cable);
// InputError naming --time and --elements when the run's minimal work is not affordable.
void check_work(const dynamics::ChainSimulationOptions& run);

}  // namespace helicoseir::report
