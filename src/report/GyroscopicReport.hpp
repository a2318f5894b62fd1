#pragma once
// The reports of `stability --3d`, built from its results: the verdict in space of one planar relative
// equilibrium (the gyroscopic spectrum of the ANCF cable in space about it) as one JSON object or as a
// readable table. Dimensionless like the library (eigenvalues in sqrt(g/l)); with SI input the rates in 1/s
// under "si".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ancf/EquilibriumStability.hpp"
#include "chain/PaperCases.hpp"
#include "common/Scales.hpp"
#include "gyroscopic/GyroscopicState.hpp"
#include "lumped/ModelKind.hpp"

namespace helicoseir::report {

struct GyroscopicReportSettings {
  PhysicalScales scales;
  bool si = false;                           // SI input was given: add the SI values
  ancf::AnalysisOptions analysis;            // the statics and the mesh (elements: the lumped chain's beads)
  lumped::ModelKind model = lumped::ModelKind::Ancf;  // the discretization
  gyroscopic::GyroscopicOptions gyroscopic;  // damping, how many eigenvalues are listed
};

// Mode n (0: the vertical state) at alpha through gyroscopic::analyze_state, its failures turned into the
// errors the command maps to exit codes (decided from StateFailure): a mode below its continuum branch point
// InputError naming alpha_n; absent on the mesh, failed statics or spectrum ConvergenceError.
gyroscopic::GyroscopicState analyze_gyroscopic_point(double alpha, int mode, const GyroscopicReportSettings& settings);

// InputError naming --ei or --pointwise-strain when `analysis` asks the lumped chain for what it does not
// have (a bending stiffness, the ANCF strain interpolation).
void require_model_options(lumped::ModelKind model, const ancf::AnalysisOptions& analysis);

// The discretization in words: "64 ANCF elements" or "1600 beads (lumped chain)".
std::string mesh_text(lumped::ModelKind model, int elements);
// The mesh without --elements: in the plane default_elements, in space default_elements_in_space, or the
// lumped chain's beads (StabilityReport.hpp).
int default_mesh(lumped::ModelKind model, bool in_space, double alpha);

// "stable", "flutter" or "divergence".
std::string verdict_name(gyroscopic::Verdict verdict);

// The statics' warnings, the mesh flags (a negative stiffness count other than the continuum's: a coarse mesh's
// false divergence), and with damping a count of unstable eigenvalues other than the negative stiffness
// count (Kelvin-Tait-Chetaev says they are equal: a mismatch means an eigenvalue was missed or misplaced).
std::vector<std::string> gyroscopic_warnings(const gyroscopic::GyroscopicState& point, const GyroscopicReportSettings& settings);

// alpha, mode, elements, model, verdict, max_real_part (0 when stable), flutter_frequency (null unless
// flutter), negative_in_plane, negative_out_of_plane, unstable_count, eigenvalues ([re, im], one of each
// conjugate pair, smallest modulus first), krein, damping, symmetry_removed, warnings; "si" with SI input.
nlohmann::ordered_json gyroscopic_json(const gyroscopic::GyroscopicState& point, const GyroscopicReportSettings& settings);

// The same as an aligned table: the verdict and counts, then one row per listed eigenvalue.
std::string gyroscopic_table(const gyroscopic::GyroscopicState& point, const GyroscopicReportSettings& settings);

// The listed eigenvectors (a state computed with settings.gyroscopic.eigenvectors) as shapes, one row per node
// and eigenvector: k,re_lambda,im_lambda,s,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im. k numbers the
// eigenvalues as the JSON lists them; s is the undeformed arc length of the node (l), x, y, z its equilibrium
// position (l), d* the nodal displacement of the eigenvector x (x^H M x = 1 with mu = l = 1, its largest
// component real positive), real and imaginary parts: the motion is Re(x e^{lambda t}).
std::string eigenvector_csv(const gyroscopic::GyroscopicState& point, const GyroscopicReportSettings& settings);

// The paper's two cases in space, each undamped and with the paper's damping (gamma = 10 1/s relative to the
// rotating frame), on the paper's chain scales.
struct GyroscopicCase {
  chain::PaperCase paper;
  double damping_per_s = 0.0;
  gyroscopic::GyroscopicState point;
};
// Throws ConvergenceError when a case's statics or spectrum fail.
std::vector<GyroscopicCase> analyze_paper_cases_in_space(const ancf::AnalysisOptions& analysis);

// mode,alpha,omega_rad_s,damping_per_s,verdict,max_real_part_per_s,flutter_frequency_rad_s,negative_in_plane,
// negative_out_of_plane,unstable_count: one row per case and damping (rates in 1/s, empty frequency when none).
std::string gyroscopic_cases_csv(const std::vector<GyroscopicCase>& cases);
// The same as a Markdown table.
std::string gyroscopic_cases_markdown(const std::vector<GyroscopicCase>& cases);

}  // namespace helicoseir::report
