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
#include "gyroscopic/GyroscopicSpectrum.hpp"

namespace helicoseir::report {

struct GyroscopicReportSettings {
  PhysicalScales scales;
  bool si = false;                           // SI input was given: add the SI values
  ancf::AnalysisOptions analysis;            // the statics and the mesh
  gyroscopic::GyroscopicOptions gyroscopic;  // damping, how many eigenvalues are listed
};

// One planar relative equilibrium and its spectrum in space.
struct GyroscopicPoint {
  ancf::EquilibriumStability statics;        // the equilibrium on the cable in space (z = 0)
  gyroscopic::GyroscopicSpectrum spectrum;   // status Failed when the spectrum was not found
};

// Mode n (0: the vertical state) at alpha on the cable in space. Throws what ancf::analyze_mode throws
// (ConvergenceError, DiscreteModeAbsent, InputError); a failed spectrum is returned with its status.
GyroscopicPoint analyze_gyroscopic_point(double alpha, int mode, const GyroscopicReportSettings& settings);

// "stable", "flutter" or "divergence".
std::string verdict_name(gyroscopic::Verdict verdict);

// Why a spectrum failed, for the message of exit 3 (from its Failure, and what the solver said).
std::string spectrum_failure_text(const gyroscopic::GyroscopicSpectrum& spectrum);

// The statics' warnings, and with damping a count of unstable eigenvalues other than the negative stiffness
// count (Kelvin-Tait-Chetaev says they are equal: a mismatch means an eigenvalue was missed or misplaced).
std::vector<std::string> gyroscopic_warnings(const GyroscopicPoint& point, const GyroscopicReportSettings& settings);

// alpha, mode, elements, model, verdict, max_real_part (0 when stable), flutter_frequency (null unless
// flutter), negative_in_plane, negative_out_of_plane, unstable_count, eigenvalues ([re, im], one of each
// conjugate pair, smallest modulus first), krein, damping, symmetry_removed, warnings; "si" with SI input.
nlohmann::ordered_json gyroscopic_json(const GyroscopicPoint& point, const GyroscopicReportSettings& settings);

// The same as an aligned table: the verdict and counts, then one row per listed eigenvalue.
std::string gyroscopic_table(const GyroscopicPoint& point, const GyroscopicReportSettings& settings);

// The paper's two cases in space, each undamped and with the paper's damping (gamma = 10 1/s relative to the
// rotating frame), on the paper's chain scales.
struct GyroscopicCase {
  chain::PaperCase paper;
  double damping_per_s = 0.0;
  GyroscopicPoint point;
};
// Throws ConvergenceError when a case's statics or spectrum fail.
std::vector<GyroscopicCase> analyze_paper_cases_in_space(const ancf::AnalysisOptions& analysis);

// mode,alpha,omega_rad_s,damping_per_s,verdict,max_real_part_per_s,flutter_frequency_rad_s,negative_in_plane,
// negative_out_of_plane,unstable_count: one row per case and damping (rates in 1/s, empty frequency when none).
std::string gyroscopic_cases_csv(const std::vector<GyroscopicCase>& cases);
// The same as a Markdown table.
std::string gyroscopic_cases_markdown(const std::vector<GyroscopicCase>& cases);

}  // namespace helicoseir::report
