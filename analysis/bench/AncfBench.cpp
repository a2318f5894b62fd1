// The ANCF cable at the paper's third form (64 elements): assembly in units of one residual evaluation,
// the static solve in units of one tangent assembly, the eigen-solve in units of one LDL^T inertia count.
// The stability sweep of issue 4 (the vertical state and modes 1-5, 50 points each, 64 elements) in units
// of one tangent assembly, with its time per point split into shooting, statics and eigen-solve.
#include "PaperCase.hpp"
#include "ancf/EquilibriumStability.hpp"
#include "ancf/StabilitySweep.hpp"

namespace helicoseir::bench {
namespace {

struct AncfCase {
  ancf::AnalysisOptions options;
  ancf::CableModel<2> model = ancf::make_model(kAlpha, options);
  Eigen::VectorXd start = model.from_equilibrium(third_form());
  Eigen::VectorXd equilibrium = ancf::solve_static(model, start, options.statics).q;
  Eigen::SparseMatrix<double> stiffness = model.tangent_stiffness(equilibrium);
};

const AncfCase& ancf_case() {
  static const AncfCase c;
  return c;
}

double one_residual() { return ancf_case().model.static_residual(ancf_case().start)(0); }

double one_assembly() {
  static Eigen::SparseMatrix<double> k = ancf_case().stiffness;
  ancf_case().model.tangent_stiffness(ancf_case().start, k);
  return k.coeff(0, 0);
}

double one_inertia_count() { return ancf::negative_inertia(ancf_case().stiffness); }

void BM_AncfAssembly(benchmark::State& state) {
  Eigen::SparseMatrix<double> k = ancf_case().stiffness;
  run_against_baseline(state, "residuals", one_residual, [&] {
    ancf_case().model.tangent_stiffness(ancf_case().start, k);
    return k.coeff(0, 0);
  });
}
BENCHMARK(BM_AncfAssembly);

void BM_AncfStatic(benchmark::State& state) {
  run_against_baseline(state, "assemblies", one_assembly, [] {
    return ancf::solve_static(ancf_case().model, ancf_case().start, ancf_case().options.statics).iterations;
  });
}
BENCHMARK(BM_AncfStatic);

void BM_AncfEigen(benchmark::State& state) {
  const double lower_bound = -kAlpha - 1.0;  // -omega^2 - g/l, below every eigenvalue of the tensioned cable
  run_against_baseline(state, "inertias", one_inertia_count, [&] {
    return ancf::modal_analysis(ancf_case().stiffness, ancf_case().model.mass(), lower_bound,
                                ancf_case().options.stability).unstable_count;
  });
}
BENCHMARK(BM_AncfEigen);

// Shooting seed, statics and eigen-solve of one point, as a stability sweep does it at every alpha.
void BM_StabilityPoint(benchmark::State& state) {
  run_against_baseline(state, "shots", one_shot, [] {
    return ancf::analyze_equilibrium(third_form(), ancf_case().options).modal.unstable_count;
  });
}
BENCHMARK(BM_StabilityPoint)->Unit(benchmark::kMillisecond);

// What `helicoseir stability --modes 1-5 --alpha-max A --points 50` computes (the vertical state included;
// mode 5 exists only above alpha_5 = 55.73). The split counters are the sweep's own wall-clock timings per
// point (all points, the vertical state's included), in ms; "assemblies" is the whole sweep's CPU time in units of one tangent assembly.
void BM_StabilitySweep(benchmark::State& state) {
  ancf::SweepOptions sweep;
  sweep.modes = {0, 1, 2, 3, 4, 5};
  sweep.alpha_max = static_cast<double>(state.range(0));
  sweep.points = 50;
  double shooting = 0.0, statics = 0.0, eigen = 0.0;
  long points = 0;
  run_against_baseline(state, "assemblies", one_assembly, [&] {
    const std::vector<ancf::BranchStability> branches = ancf::sweep_stability(sweep);
    for (const auto& b : branches) {
      shooting += b.shooting_seconds;
      for (const auto& p : b.points) {
        statics += p.statics_seconds;
        eigen += p.eigen_seconds;
      }
      points += static_cast<long>(b.points.size());
    }
    return branches.size();
  });
  const double per_point_ms = 1e3 / static_cast<double>(points);
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(state.iterations());
  state.counters["shooting_ms"] = shooting * per_point_ms;
  state.counters["statics_ms"] = statics * per_point_ms;
  state.counters["eigen_ms"] = eigen * per_point_ms;
}
BENCHMARK(BM_StabilitySweep)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace helicoseir::bench
