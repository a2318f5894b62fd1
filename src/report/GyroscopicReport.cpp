#include "report/GyroscopicReport.hpp"

#include <algorithm>
#include <complex>
#include <sstream>

#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "gyroscopic/ModelFamily.hpp"
#include "report/StabilityReport.hpp"
#include "report/TextTable.hpp"
#include "shooting/ContinuumReference.hpp"

namespace helicoseir::report {

namespace {

using Json = nlohmann::ordered_json;

// A rate in sqrt(g/l) in 1/s (or rad/s for a frequency).
double per_second(double rate, const PhysicalScales& scales) { return rate / scales.time_scale(); }

Json flutter_frequency(const gyroscopic::GyroscopicSpectrum& s, double unit) {
  return s.verdict == gyroscopic::Verdict::Flutter ? Json(round_significant(s.frequency * unit)) : Json();
}

Json eigenvalue_list(const gyroscopic::GyroscopicSpectrum& s, double unit) {
  Json list = Json::array();
  for (const std::complex<double> l : s.eigenvalues) {
    list.push_back({round_significant(l.real() * unit), round_significant(l.imag() * unit)});
  }
  return list;
}

Json si_json(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  const PhysicalScales& scales = settings.scales;
  const double unit = per_second(1.0, scales);
  Json si;
  si["omega_rad_s"] = round_significant(scales.omega_from_alpha(p.alpha));
  si["damping_per_s"] = round_significant(settings.gyroscopic.damping * unit);
  si["max_real_part_per_s"] = round_significant(p.spectrum.growth_rate * unit);
  si["flutter_frequency_rad_s"] = flutter_frequency(p.spectrum, unit);
  si["eigenvalues_per_s"] = eigenvalue_list(p.spectrum, unit);
  return si;
}

std::string krein_text(int sign) { return sign > 0 ? "+1" : sign < 0 ? "-1" : "0"; }

std::string summary_table(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  const gyroscopic::GyroscopicSpectrum& s = p.spectrum;
  const auto with_si = [&](double rate, const std::string& unit) {
    std::string text = format_number(rate, 6) + " sqrt(g/l)";
    if (settings.si) text += " = " + format_number(per_second(rate, settings.scales), 6) + " " + unit;
    return text;
  };
  std::vector<std::vector<std::string>> rows = {
      {"alpha", format_number(p.alpha, 12)},
      {"mode", std::to_string(p.mode)},
      {"elements", mesh_text(p.model, p.elements)},
      {"verdict", verdict_name(s.verdict)},
      {"max real part", with_si(s.growth_rate, "1/s")},
      {"flutter frequency", s.verdict == gyroscopic::Verdict::Flutter ? with_si(s.frequency, "rad/s") : "-"},
      {"negative stiffness", std::to_string(s.negative_in_plane) + " in plane, " +
                                 std::to_string(s.negative_out_of_plane) + " out of plane"},
      {"unstable eigenvalues", std::to_string(s.unstable_count)},
      {"damping", with_si(settings.gyroscopic.damping, "1/s")},
      {"rotation symmetry", s.symmetry_removed ? "removed (fixed angular momentum)" : "none (vertical state)"},
  };
  if (settings.si) rows.insert(rows.begin() + 1, {"omega", format_number(settings.scales.omega_from_alpha(p.alpha), 12) + " rad/s"});
  return aligned(rows, Values::Left);
}

std::string eigenvalue_table(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"k", "Re lambda (sqrt(g/l))", "Im lambda (sqrt(g/l))", "Krein"};
  if (settings.si) header.insert(header.end(), {"Re (1/s)", "Im (rad/s)"});
  rows.push_back(header);
  const auto& values = p.spectrum.eigenvalues;
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::vector<std::string> row = {std::to_string(k + 1), format_number(values[k].real(), 9),
                                    format_number(values[k].imag(), 9), krein_text(p.spectrum.krein[k])};
    if (settings.si) {
      row.push_back(format_number(per_second(values[k].real(), settings.scales), 9));
      row.push_back(format_number(per_second(values[k].imag(), settings.scales), 9));
    }
    rows.push_back(row);
  }
  return aligned(rows, Values::Right);
}

// Why a spectrum failed, for the message of exit 3.
std::string spectrum_failure_text(const gyroscopic::GyroscopicSpectrum& spectrum) {
  std::string why;
  switch (spectrum.failure) {
    case gyroscopic::Failure::NotPlanar: why = "the equilibrium is not planar"; break;
    case gyroscopic::Failure::StiffnessModes: why = "the stiffness modes of a block were not found"; break;
    case gyroscopic::Failure::QuadraticSpectrum: why = "the reduced quadratic eigenproblem did not converge"; break;
    case gyroscopic::Failure::None: why = "the spectrum was not computed"; break;
  }
  return spectrum.detail.empty() ? why : why + " (" + spectrum.detail + ")";
}

// One case's row: the fields of gyroscopic_cases_csv.
std::vector<std::string> case_fields(const GyroscopicCase& c) {
  const PhysicalScales scales = chain::kPaperChain.scales();
  const gyroscopic::GyroscopicSpectrum& s = c.point.spectrum;
  return {std::to_string(c.paper.mode),
          format_number(c.paper.alpha()),
          format_number(c.paper.omega),
          format_number(c.damping_per_s),
          verdict_name(s.verdict),
          format_number(per_second(s.growth_rate, scales)),
          s.verdict == gyroscopic::Verdict::Flutter ? format_number(per_second(s.frequency, scales)) : "",
          std::to_string(s.negative_in_plane),
          std::to_string(s.negative_out_of_plane),
          std::to_string(s.unstable_count)};
}

}  // namespace

gyroscopic::GyroscopicState analyze_gyroscopic_point(double alpha, int mode, const GyroscopicReportSettings& settings) {
  gyroscopic::GyroscopicState p = gyroscopic::analyze_state(settings.analysis, alpha, mode, settings.gyroscopic, settings.model);
  const std::string where = "mode " + std::to_string(mode) + " at alpha = " + format_number(alpha, 6);
  switch (p.failure) {
    case gyroscopic::StateFailure::None: break;
    case gyroscopic::StateFailure::ModeAbsent: {
      const shooting::ContinuumReference continuum;
      if (!continuum.mode_exists(mode, alpha)) {
        throw InputError("mode " + std::to_string(mode) + " does not exist at alpha = " + format_number(alpha) +
                         ": it needs alpha > alpha_" + std::to_string(mode) + " = " +
                         format_number(continuum.critical_alpha(mode)));
      }
      throw ConvergenceError(p.detail);
    }
    case gyroscopic::StateFailure::Statics: throw ConvergenceError("the planar statics of " + where + " failed: " + p.detail);
    case gyroscopic::StateFailure::Spectrum:
      throw ConvergenceError("the spectrum in space of " + where + " failed: " + spectrum_failure_text(p.spectrum) +
                             "; other --elements may help");
  }
  return p;
}

void require_model_options(lumped::ModelKind model, const ancf::AnalysisOptions& analysis) {
  if (model != lumped::ModelKind::Lumped) return;
  if (analysis.bending_stiffness != 0.0) {
    throw InputError("--ei: EI/(mu g l^3) = " + format_number(analysis.bending_stiffness) + " is out of range with "
                     "--model lumped; valid: 0 (the beads carry no bending stiffness)");
  }
  if (analysis.discretization.strain_degree == ancf::Discretization::kPointwiseStrain) {
    throw InputError("--pointwise-strain: an option of the ANCF cable's strain; valid only with --model ancf");
  }
}

std::string mesh_text(lumped::ModelKind model, int elements) {
  return model == lumped::ModelKind::Lumped ? std::to_string(elements) + " beads (lumped chain)"
                                            : std::to_string(elements) + " ANCF elements";
}

int default_mesh(lumped::ModelKind model, bool in_space, double alpha) {
  if (model == lumped::ModelKind::Lumped) return kDefaultBeads;
  return in_space ? default_elements_in_space(alpha) : default_elements(alpha);
}

std::string verdict_name(gyroscopic::Verdict verdict) {
  switch (verdict) {
    case gyroscopic::Verdict::Stable: return "stable";
    case gyroscopic::Verdict::Flutter: return "flutter";
    case gyroscopic::Verdict::Divergence: return "divergence";
  }
  return "stable";  // unreachable: every enumerator is handled above
}

std::vector<std::string> gyroscopic_warnings(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  std::vector<std::string> warnings = p.planar.warnings;  // PlanarLocking's own message among them
  const gyroscopic::GyroscopicSpectrum& s = p.spectrum;
  const int continuum = gyroscopic::continuum_negative_count(p.mode, p.alpha);
  for (const gyroscopic::StateWarning w : p.warnings) {
    if (w == gyroscopic::StateWarning::PlanarLocking) continue;
    if (w == gyroscopic::StateWarning::FrequencyPairReversed) {
      warnings.push_back("this discretization puts a pair of mode " + std::to_string(p.mode) +
                         "'s rotating-frame frequencies at its branch point, omega - W_(n-m) and W_(n+m) - omega "
                         "(opposite Krein signature), in the reverse of the continuum's order: next to the branch "
                         "point the pair may collide, a flutter window the continuum does not have; use more "
                         "--elements");
      continue;
    }
    const bool out = w == gyroscopic::StateWarning::OutOfPlaneCountMismatch;
    warnings.push_back(std::string(out ? "out-of-plane" : "in-plane") + " negative stiffness count " +
                       std::to_string(out ? s.negative_out_of_plane : s.negative_in_plane) + " differs from the " +
                       "continuum's " + std::to_string(continuum) + (out ? " (a false out-of-plane divergence from "
                                                                           "spurious compression on a coarse mesh)" : "") +
                       "; use more --elements");
  }
  if (settings.gyroscopic.damping > 0.0 && s.unstable_count != s.negative_stiffness()) {
    warnings.push_back("with damping " + format_number(settings.gyroscopic.damping, 6) + ", " +
                       std::to_string(s.unstable_count) + " eigenvalues have a positive real part but the stiffness "
                       "has " + std::to_string(s.negative_stiffness()) +
                       " negative directions (Kelvin-Tait-Chetaev: they must be equal); try more --elements");
  }
  return warnings;
}

nlohmann::ordered_json gyroscopic_json(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  const gyroscopic::GyroscopicSpectrum& s = p.spectrum;
  Json j;
  j["alpha"] = round_significant(p.alpha);
  j["mode"] = p.mode;
  j["elements"] = p.elements;
  j["model"] = lumped::model_kind_name(p.model);
  j["verdict"] = verdict_name(s.verdict);
  j["max_real_part"] = round_significant(s.growth_rate);
  j["flutter_frequency"] = flutter_frequency(s, 1.0);
  j["negative_in_plane"] = s.negative_in_plane;
  j["negative_out_of_plane"] = s.negative_out_of_plane;
  j["unstable_count"] = s.unstable_count;
  j["eigenvalues"] = eigenvalue_list(s, 1.0);
  j["krein"] = s.krein;
  j["damping"] = round_significant(settings.gyroscopic.damping);
  j["symmetry_removed"] = s.symmetry_removed;
  j["warnings"] = gyroscopic_warnings(p, settings);
  if (settings.si) j["si"] = si_json(p, settings);
  return j;
}

std::vector<GyroscopicCase> analyze_paper_cases_in_space(const ancf::AnalysisOptions& analysis) {
  const PhysicalScales scales = chain::kPaperChain.scales();
  std::vector<GyroscopicCase> cases;
  for (const chain::PaperCase& paper : chain::kPaperCases) {
    for (const double damping_per_s : {0.0, chain::kPaperChain.damping}) {
      GyroscopicReportSettings settings{.scales = scales, .si = true, .analysis = analysis, .gyroscopic = {}};
      settings.gyroscopic.damping = damping_per_s * scales.time_scale();
      cases.push_back({paper, damping_per_s, analyze_gyroscopic_point(paper.alpha(), paper.mode, settings)});
    }
  }
  return cases;
}

std::string gyroscopic_cases_csv(const std::vector<GyroscopicCase>& cases) {
  std::ostringstream out;
  out << "mode,alpha,omega_rad_s,damping_per_s,verdict,max_real_part_per_s,flutter_frequency_rad_s,"
         "negative_in_plane,negative_out_of_plane,unstable_count\n";
  for (const GyroscopicCase& c : cases) {
    const std::vector<std::string> fields = case_fields(c);
    for (std::size_t k = 0; k < fields.size(); ++k) out << (k ? "," : "") << fields[k];
    out << '\n';
  }
  return out.str();
}

std::string gyroscopic_cases_markdown(const std::vector<GyroscopicCase>& cases) {
  std::ostringstream out;
  out << "| form | alpha | omega (rad/s) | damping (1/s) | verdict in space | max Re (1/s) | flutter frequency "
         "(rad/s) | negative stiffness in plane | out of plane | eigenvalues with Re > 0 |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const GyroscopicCase& c : cases) {
    std::vector<std::string> fields = case_fields(c);
    fields[1] = format_number(c.paper.alpha(), 6);
    fields[5] = format_number(per_second(c.point.spectrum.growth_rate, chain::kPaperChain.scales()), 6);
    if (!fields[6].empty()) fields[6] = format_number(per_second(c.point.spectrum.frequency, chain::kPaperChain.scales()), 6);
    out << '|';
    for (const std::string& f : fields) out << ' ' << (f.empty() ? "-" : f) << " |";
    out << '\n';
  }
  return out.str();
}

std::string gyroscopic_table(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  return summary_table(p, settings) + "\nEigenvalues lambda of (lambda^2 M + lambda G + K) x = 0, one of each "
                                      "conjugate pair, smallest modulus first:\n\n" +
         eigenvalue_table(p, settings);
}

namespace {

// eigenvector_csv's rows on the state's model in space.
template <class Model>
std::string eigenvector_rows(const gyroscopic::GyroscopicState& p, const Model& model) {
  const gyroscopic::GyroscopicSpectrum& s = p.spectrum;
  const auto equilibrium = model.node_positions(p.q);
  std::ostringstream out;
  out << "k,re_lambda,im_lambda,s,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im\n";
  for (Eigen::Index k = 0; k < s.eigenvectors.cols(); ++k) {
    // Positions are coordinates: the nodes of a vector of coordinates are its nodal displacements.
    const auto re = model.node_positions(s.eigenvectors.col(k).real());
    const auto im = model.node_positions(s.eigenvectors.col(k).imag());
    for (std::size_t node = 0; node < equilibrium.size(); ++node) {
      out << k + 1 << ',' << format_number(s.eigenvalues[k].real()) << ',' << format_number(s.eigenvalues[k].imag())
          << ',' << format_number(static_cast<double>(node) / p.elements);  // a uniform mesh
      for (const auto* point : {&equilibrium[node], &re[node], &im[node]}) {
        for (int c = 0; c < 3; ++c) out << ',' << format_number((*point)[c]);
      }
      out << '\n';
    }
  }
  return out.str();
}

}  // namespace

std::string eigenvector_csv(const gyroscopic::GyroscopicState& p, const GyroscopicReportSettings& settings) {
  return gyroscopic::with_model_family(p.model, [&](auto family) {
    using Spatial = typename decltype(family)::Spatial;
    return eigenvector_rows(p, gyroscopic::make_family_model<Spatial>(p.alpha, settings.analysis));
  });
}

}  // namespace helicoseir::report
