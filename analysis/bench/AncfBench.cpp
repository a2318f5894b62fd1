// The ANCF cable at the paper's third form (64 elements): assembly in units of one residual evaluation,
// the static solve in units of one tangent assembly, the eigen-solve in units of one LDL^T inertia count.
#include "PaperCase.hpp"
#include "ancf/EquilibriumStability.hpp"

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

double residual_seconds() {
  static const double s = seconds_per_call([] { return ancf_case().model.static_residual(ancf_case().start)(0); });
  return s;
}

double assembly_seconds() {
  static Eigen::SparseMatrix<double> k = ancf_case().stiffness;
  static const double s = seconds_per_call([] {
    ancf_case().model.tangent_stiffness(ancf_case().start, k);
    return k.coeff(0, 0);
  });
  return s;
}

double inertia_seconds() {
  static const double s = seconds_per_call([] { return ancf::negative_inertia(ancf_case().stiffness); });
  return s;
}

void BM_AncfAssembly(benchmark::State& state) {
  Eigen::SparseMatrix<double> k = ancf_case().stiffness;
  run_against_baseline(state, "residuals", residual_seconds(), [&] {
    ancf_case().model.tangent_stiffness(ancf_case().start, k);
    return k.coeff(0, 0);
  });
}
BENCHMARK(BM_AncfAssembly);

void BM_AncfStatic(benchmark::State& state) {
  run_against_baseline(state, "assemblies", assembly_seconds(), [] {
    return ancf::solve_static(ancf_case().model, ancf_case().start, ancf_case().options.statics).iterations;
  });
}
BENCHMARK(BM_AncfStatic);

void BM_AncfEigen(benchmark::State& state) {
  const double lower_bound = -kAlpha - 1.0;  // -omega^2 - g/l, below every eigenvalue of the tensioned cable
  run_against_baseline(state, "inertias", inertia_seconds(), [&] {
    return ancf::modal_analysis(ancf_case().stiffness, ancf_case().model.mass(), lower_bound,
                                ancf_case().options.stability).unstable_count;
  });
}
BENCHMARK(BM_AncfEigen);

// Shooting seed, statics and eigen-solve of one point, as a stability sweep does it at every alpha.
void BM_StabilityPoint(benchmark::State& state) {
  run_against_baseline(state, "shots", shot_seconds(), [] {
    return ancf::analyze_equilibrium(third_form(), ancf_case().options).modal.unstable_count;
  });
}
BENCHMARK(BM_StabilityPoint)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace helicoseir::bench
