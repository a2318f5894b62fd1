// Pseudo-arclength continuation on the helicoseir, in units of one bare shot.
#include <Eigen/Core>

#include "PaperCase.hpp"
#include "continuation/BifurcationDiagram.hpp"
#include "continuation/HelicoseirProblems.hpp"

namespace helicoseir::bench {
namespace {

// One step along the mode-3 branch from the paper's point: the first point's correction, a tangent
// predictor and the Newton corrector, with the fold and branch-point tests evaluated.
double continuation_step() {
  const continuation::ModeBranchProblem problem(solver());
  continuation::Options options;
  options.max_points = 2;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(1, third_form().y_free);
  const Eigen::VectorXd direction = Eigen::Vector2d(0.0, 1.0);
  const continuation::Branch b =
      continuation::trace(problem, u0, continuation::ModeBranchProblem::parameter(kAlpha), direction, options);
  return b.points.back().lambda;
}

void BM_ContinuationStep(benchmark::State& state) {
  run_against_baseline(state, "shots", one_shot, continuation_step);
}
BENCHMARK(BM_ContinuationStep);

// The whole job of analysis/bench/run in-process: modes 1-5 to alpha = 200 with nine labelled points.
void BM_Diagram(benchmark::State& state) {
  continuation::DiagramSettings settings;
  settings.labels = {2, 5, 10, 14.7, 20, 40.8, 50, 100, 200};
  settings.shape_samples = 2;
  run_against_baseline(state, "shots", one_shot,
                       [&] { return continuation::compute_diagram(settings).point_count(); });
}
BENCHMARK(BM_Diagram)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace helicoseir::bench
