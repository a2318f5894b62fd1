// stability: one equilibrium's modal stability in the plane (as `helicoseir stability --mode`) or its
// gyroscopic spectrum in space.
#include <complex>
#include <optional>
#include <string>

#include "ancf/StabilitySweep.hpp"
#include "common/Errors.hpp"
#include "common/Format.hpp"
#include "common/Limits.hpp"
#include "common/OptionText.hpp"
#include "common/Stiffness.hpp"
#include "lumped/ModelKind.hpp"
#include "python/Bindings.hpp"
#include "python/Input.hpp"
#include "report/GyroscopicReport.hpp"
#include "report/StabilityReport.hpp"

namespace helicoseir::python {

namespace {

using namespace pybind11::literals;

// The keywords of the mesh and the chain, as the command line's options of the same names.
struct ChainKeywords {
  std::optional<long long> elements;
  StiffnessInput stiffness;  // ea, ei, density (common/Stiffness.hpp)
  std::optional<long long> eigenvalues;  // default: 6 in the plane, 12 in space
  double accuracy;
  bool pointwise_strain;
  lumped::ModelKind model = lumped::ModelKind::Ancf;  // space=3 only
};

ancf::AnalysisOptions analysis_options(const ChainKeywords& k, bool in_space, double alpha, const PhysicalScales& s) {
  ancf::AnalysisOptions a;
  a.elements = k.elements ? integer_in("--elements", *k.elements, 1, kMaxElements)
                          : report::default_mesh(k.model, in_space, alpha);
  a.refine_mesh_for_shape = !k.elements;  // as the command line's single point
  check_stiffness_keywords(k.stiffness);
  a.axial_stiffness = k.stiffness.axial_ratio(s, a.axial_stiffness);  // default: the analysis's 1e6
  a.bending_stiffness = k.stiffness.bending_ratio(s);
  a.stability.eigenvalues = k.eigenvalues ? integer_in("--eigenvalues", *k.eigenvalues, 1, 50) : 6;
  a.shooting.accuracy = number_in("--accuracy", k.accuracy, 0.0, 1.0, "0 < accuracy <= 1");
  if (k.pointwise_strain) a.discretization.strain_degree = ancf::Discretization::kPointwiseStrain;
  a.validate();
  report::require_model_options(k.model, a);
  return a;
}

// Locking of the default element is a numerical failure; with pointwise_strain it is what was asked for.
void refuse_locking(const ancf::EquilibriumStability& r, bool pointwise_strain,
                    lumped::ModelKind model = lumped::ModelKind::Ancf) {
  if (pointwise_strain || !r.locking_suspected) return;
  throw ConvergenceError("the equilibrium at alpha = " + format_number(r.alpha, 6) + ", mode " +
                         std::to_string(r.mode) + " on " + report::mesh_text(model, r.elements) +
                         " is not trustworthy: " + r.warnings.front());
}

// What both spaces report of the planar statics.
py::dict statics_fields(const ancf::EquilibriumStability& r) {
  return py::dict("alpha"_a = r.alpha, "mode"_a = r.mode, "elements"_a = r.elements, "refined_from"_a = r.refined_from,
                  "y_free"_a = r.y_free, "y_free_shooting"_a = r.y_free_shooting, "x_free"_a = r.x_free,
                  "min_tension"_a = r.min_tension, "max_tension_error"_a = r.max_tension_error,
                  "newton_iterations"_a = r.newton_iterations, "warnings"_a = r.warnings);
}

py::object planar_record(const ancf::EquilibriumStability& r, const report::StabilityReportSettings& settings) {
  py::dict d = statics_fields(r);
  d["space"] = 2;
  d["eigenvalues"] = array(r.modal.eigenvalues);
  d["eigenvectors"] = matrix(r.modal.eigenvectors);
  d["unstable_count"] = r.modal.unstable_count;
  d["inertia_unstable_count"] = r.modal.inertia_unstable;
  // The plane's K is symmetric: an unstable direction is a divergence, never a flutter.
  d["verdict"] = r.modal.unstable_count > 0 ? "divergence" : "stable";
  d["q"] = array(r.q);
  d["si"] = settings.si ? from_json(report::si_json(r, settings.scales)) : py::none();
  return record(d);
}

py::object spatial_record(const gyroscopic::GyroscopicState& p, const report::GyroscopicReportSettings& settings) {
  const gyroscopic::GyroscopicSpectrum& g = p.spectrum;
  py::dict d = statics_fields(p.planar);
  d["space"] = 3;
  d["model"] = lumped::model_kind_name(p.model);
  d["eigenvalues"] = py::array_t<std::complex<double>>(static_cast<py::ssize_t>(g.eigenvalues.size()), g.eigenvalues.data());
  d["eigenvectors"] = matrix(g.eigenvectors);
  d["krein"] = g.krein;
  d["unstable_count"] = g.unstable_count;
  d["verdict"] = report::verdict_name(g.verdict);
  d["growth_rate"] = g.growth_rate;
  d["frequency"] = g.frequency;
  d["max_real_part"] = g.max_real_part;
  d["negative_in_plane"] = g.negative_in_plane;
  d["negative_out_of_plane"] = g.negative_out_of_plane;
  d["in_plane_stiffness"] = array(g.in_plane_stiffness);
  d["out_of_plane_stiffness"] = array(g.out_of_plane_stiffness);
  d["symmetry_removed"] = g.symmetry_removed;
  d["q"] = array(p.q);
  const nlohmann::ordered_json j = report::gyroscopic_json(p, settings);
  d["warnings"] = report::gyroscopic_warnings(p, settings);
  d["si"] = settings.si ? from_json(j["si"]) : py::none();
  return record(d);
}

py::object in_plane(double alpha, int mode, const report::StabilityReportSettings& settings, bool pointwise_strain) {
  ancf::EquilibriumStability r;
  {
    const py::gil_scoped_release released;
    r = ancf::analyze_mode<2>(alpha, mode, settings.analysis);
  }
  refuse_locking(r, pointwise_strain);
  return planar_record(r, settings);
}

py::object in_space(double alpha, int mode, report::GyroscopicReportSettings& settings, double damping,
                    std::optional<long long> eigenvalues, bool pointwise_strain) {
  // With SI input every rate is in 1/s, the damping too (as stability --3d --omega).
  settings.gyroscopic.damping = settings.si ? damping * settings.scales.time_scale() : damping;
  if (eigenvalues) settings.gyroscopic.eigenvalues = static_cast<int>(*eigenvalues);
  settings.gyroscopic.eigenvectors = true;
  settings.gyroscopic.validate();
  gyroscopic::GyroscopicState p;
  {
    const py::gil_scoped_release released;
    p = report::analyze_gyroscopic_point(alpha, mode, settings);  // failures thrown as stability --3d's
  }
  refuse_locking(p.planar, pointwise_strain, settings.model);
  return spatial_record(p, settings);
}

// The model keyword as the command line's --model reads it (ancf when not given).
lumped::ModelKind model_keyword(const std::optional<std::string>& model) {
  if (!model) return lumped::ModelKind::Ancf;
  try {
    return lumped::parse_model_kind(*model);
  } catch (const InputError& e) {
    throw InputError(std::string("--model: ") + e.what());
  }
}

py::object stability(std::optional<double> alpha, long long mode, std::optional<double> omega, double length,
                     double gravity, long long space, double damping, std::optional<long long> elements,
                     std::optional<double> ea, std::optional<double> ei, std::optional<double> density,
                     std::optional<long long> eigenvalues, double accuracy, bool pointwise_strain,
                     std::optional<std::string> model) {
  const PhysicalScales s = scales(length, gravity);
  const double a = rotation_alpha(alpha, omega, s);
  const int n = integer_in("--mode", mode, 0, kMaxMode);
  if (space != 2 && space != 3) throw InputError("space: " + std::to_string(space) + " is neither 2 (the plane) nor 3");
  number_from_to("--damping", damping, 0.0, kMaxDamping, kDampingRangeText);
  const ChainKeywords k{elements, {.ea = ea, .ei = ei, .density = density}, eigenvalues, accuracy,
                        pointwise_strain, model_keyword(model)};
  if (space == 2) {
    if (damping != 0.0) throw InputError("--damping requires --3d");
    if (model) throw InputError("--model requires --3d");
    const report::StabilityReportSettings settings{.scales = s, .analysis = analysis_options(k, false, a, s),
                                                   .si = omega.has_value()};
    return in_plane(a, n, settings, pointwise_strain);
  }
  report::GyroscopicReportSettings settings{.scales = s, .si = omega.has_value(), .analysis = analysis_options(k, true, a, s),
                                            .model = k.model, .gyroscopic = {}};
  return in_space(a, n, settings, damping, eigenvalues, pointwise_strain);
}

}  // namespace

void bind_stability(py::module_& m) {
  m.def("stability", &stability, py::arg("alpha") = py::none(), py::arg("mode") = 1, py::kw_only(),
        py::arg("omega") = py::none(), py::arg("length") = 1.0, py::arg("gravity") = 9.81, py::arg("space") = 2,
        py::arg("damping") = 0.0, py::arg("elements") = py::none(), py::arg("ea") = py::none(),
        py::arg("ei") = py::none(),
        py::arg("density") = py::none(), py::arg("eigenvalues") = py::none(), py::arg("accuracy") = 1e-8,
        py::arg("pointwise_strain") = false, py::arg("model") = py::none(),
        R"(stability(alpha=None, mode=1, *, omega=None, length=1.0, gravity=9.81, space=2, damping=0.0,
          elements=None, ea=None, ei=None, density=None, eigenvalues=None, accuracy=1e-8, pointwise_strain=False,
          model=None)

The stability of one relative equilibrium from the ANCF cable (in space, model="lumped": the bead-spring
chain, as `stability --3d --model lumped`): the statics by Newton from the shooting
shape, then in the plane (space=2, as `helicoseir stability --mode`) the lowest eigenvalues of
K v = lambda M v, or in space (space=3) the spectrum of (lambda^2 M + lambda (G + damping M) + K) x = 0 with
the rotation symmetry removed.

alpha (0 < alpha <= 1e4) or omega (rad/s) with length (m) and gravity (m/s^2); mode: n >= 1, or 0 for the
vertical state, at most 63. damping: gamma of D = gamma M relative to the rotating frame, space=3 only,
0 to 1000, in sqrt(g/l), or in 1/s with omega. elements: 1 to 100000 (default 64, 128
in space, 256 above alpha = 100; where the default is too coarse for the shape the point is solved again on the mesh
with at most 0.1 rad per element, and refined_from names the default it replaced, else 0). ea: EA/(mu g l) (default 1e6), ei: EI/(mu g l^3) (default 0), dimensionless; with
density (mu in kg/m) they are EA in N and EI in N m^2, converted with length and gravity. eigenvalues: how
many of the lowest are listed (1 to 50; default 6 in the plane, 12 and every unstable one in space).
accuracy: of the shooting seed's y_free. pointwise_strain: the locking-prone plain Green strain, for comparison.
model: space=3 only, "ancf" (default) or "lumped"; with "lumped" elements counts the beads (default 1600, ei
must be 0).
Returns a record: alpha, mode, elements, refined_from, space (in space also model), the statics (y_free, y_free_shooting, x_free, min_tension,
max_tension_error, newton_iterations, warnings, q: the discrete equilibrium), eigenvalues, unstable_count and
verdict ("stable", "divergence" or "flutter"). In the plane: eigenvalues real in g/l, ascending,
eigenvectors (columns, M-orthonormal), inertia_unstable_count, si (as `--json` prints it). In space:
eigenvalues complex in sqrt(g/l), one of each conjugate pair, smallest modulus first; eigenvectors
(complex columns in the model's coordinates, x^H M x = 1); krein signs,
growth_rate, frequency, max_real_part, negative_in_plane, negative_out_of_plane, the stiffness eigenvalues of
each block, symmetry_removed, and si (as `--3d --json` prints it) with omega, else None.
Releases the GIL. Raises InputError or ConvergenceError (e.g. locking, or statics that do not converge).)");
}

}  // namespace helicoseir::python
