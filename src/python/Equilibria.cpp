// critical, solve and diagram: the commands of the same names, returning arrays.
#include <optional>
#include <string>

#include "common/Limits.hpp"
#include "continuation/BifurcationDiagram.hpp"
#include "python/Bindings.hpp"
#include "python/Input.hpp"
#include "report/Json.hpp"
#include "report/ModeRange.hpp"
#include "shooting/Nodes.hpp"

namespace helicoseir::python {

namespace {

using namespace pybind11::literals;

// NaN where the command line prints null (no pitchfork coefficients above kMaxAlpha).
double or_nan(const std::optional<shooting::PitchforkCoefficients>& p, double shooting::PitchforkCoefficients::*field) {
  return p ? (*p).*field : std::numeric_limits<double>::quiet_NaN();
}

py::object critical(long long modes, double length, double gravity) {
  using Row = report::CriticalRow;
  const int n = integer_in("--modes", modes, 1, kMaxSamples);
  const auto rows = report::critical_rows(linear::critical_table(n, scales(length, gravity)));
  using P = shooting::PitchforkCoefficients;
  return record(py::dict(
      "mode"_a = column(rows, [](const Row& r) { return r.value.mode; }),
      "j0"_a = column(rows, [](const Row& r) { return r.value.j0; }),
      "alpha"_a = column(rows, [](const Row& r) { return r.value.alpha; }),
      "omega"_a = column(rows, [](const Row& r) { return r.value.omega; }),
      "a2"_a = column(rows, [](const Row& r) { return or_nan(r.pitchfork, &P::a2); }),
      "onset_coefficient"_a = column(rows, [](const Row& r) { return or_nan(r.pitchfork, &P::onset_coefficient); }),
      "onset_correction"_a = column(rows, [](const Row& r) { return or_nan(r.pitchfork, &P::onset_correction); })));
}

py::object solve(std::optional<double> alpha, long long mode, std::optional<double> omega, double length,
                 double gravity, long long samples, double accuracy) {
  const PhysicalScales s = scales(length, gravity);
  const double a = rotation_alpha(alpha, omega, s);
  const int n = integer_in("--mode", mode, 1, 1000000);
  const int points = integer_in("--samples", samples, 2, kMaxSamples);
  shooting::ShootingOptions options;
  options.accuracy = number_in("--accuracy", accuracy, 0.0, 1.0, "0 < accuracy <= 1");
  py::dict fields;
  {
    const py::gil_scoped_release released;
    const shooting::ShootingSolver solver(options);
    const shooting::Equilibrium e = solver.solve(a, n, points);
    const shooting::NodeStructure nodes = shooting::find_nodes(solver, e);
    const py::gil_scoped_acquire gil;
    fields = equilibrium_fields(e);
    fields["nodes"] = array(nodes.nodes);
    fields["si"] = omega ? from_json(report::to_si_json(e, s)) : py::none();
  }
  return record(fields);
}

using BranchPoint = continuation::DiagramBranchPoint;
// A branch: one array per quantity, alpha ascending.
py::object branch_record(const continuation::DiagramBranch& b) {
  const auto& p = b.points;
  return record(py::dict(
      "mode"_a = b.mode, "alpha"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.alpha; }),
      "tau_free"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.tau_free; }),
      "y_free"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.y_free; }),
      "x_free"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.x_free; }),
      "t_top"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.t_top; }),
      "phi_top_deg"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.phi_top_deg; }),
      "top_tension"_a = column(p, [](const BranchPoint& q) { return q.equilibrium.top_tension; }),
      "step"_a = column(p, [](const BranchPoint& q) { return q.step; }),
      "newton_iterations"_a = column(p, [](const BranchPoint& q) { return q.newton_iterations; })));
}

py::object special_point_record(const continuation::DiagramSpecialPoint& p) {
  py::dict fields = equilibrium_fields(p.equilibrium);
  fields["type"] = continuation::type_code(p.type);
  fields["mode"] = p.mode;  // a BP's mode is the one born there, not the vertical state's 0
  return record(fields);
}

py::object diagram(const py::object& modes, double alpha_max, const std::vector<double>& at, double accuracy) {
  continuation::DiagramSettings settings;
  const auto [first, last] = mode_range(modes, 1, kMaxMode);
  settings.alpha_max = number_in("--alpha-max", alpha_max, 0.0, kMaxAlpha, "alpha_N of the first mode < alpha-max <= 1e4");
  // The command line's rule: modes born above alpha-max are skipped, with a warning instead of its note.
  const report::ExistingModes existing = report::existing_modes(first, last, settings.alpha_max);
  settings.first_mode = existing.first;
  settings.last_mode = existing.last;
  const std::string skipped = existing.skipped_note(settings.alpha_max);
  if (!skipped.empty()) py::module_::import("warnings").attr("warn")(skipped);
  for (const double a : at) settings.labels.push_back(number_above("--at", a, 0.0, "> 0"));
  settings.shooting.accuracy = number_in("--accuracy", accuracy, 0.0, 1.0, "0 < accuracy <= 1");
  continuation::validate(settings);
  continuation::BifurcationDiagram d;
  {
    const py::gil_scoped_release released;
    d = continuation::compute_diagram(settings, [](const std::string&) { check_interrupt(); });
  }
  py::list branches, special_points;
  for (const auto& b : d.branches) branches.append(branch_record(b));
  for (const auto& p : d.special_points) special_points.append(special_point_record(p));
  return record(py::dict("branches"_a = branches, "special_points"_a = special_points));
}

}  // namespace

void bind_equilibria(py::module_& m) {
  m.def("critical", &critical, py::arg("modes") = 5, py::kw_only(), py::arg("length") = 1.0, py::arg("gravity") = 9.81,
        R"(critical(modes=5, *, length=1.0, gravity=9.81)

The critical values alpha_n = j0n^2/4 at which mode n leaves the vertical state, as `helicoseir critical`.

modes: number of modes, 1 to 100000. length (m), gravity (m/s^2): the scales of omega.
Returns a record of arrays, one entry per mode: mode, j0 (n-th zero of J0), alpha (alpha_n), omega (the
hanging chain's angular frequency (j0n/2) sqrt(g/l) in rad/s), and the pitchfork
alpha = alpha_n + a2 tau_free^2, y_free = c_n sqrt(alpha - alpha_n) (1 + d_n (alpha - alpha_n)):
a2, onset_coefficient (c_n), onset_correction (d_n); NaN for alpha_n > 1e4.
Raises InputError for modes out of range.)");

  m.def("solve", &solve, py::arg("alpha") = py::none(), py::arg("mode") = 1, py::kw_only(),
        py::arg("omega") = py::none(), py::arg("length") = 1.0, py::arg("gravity") = 9.81, py::arg("samples") = 201,
        py::arg("accuracy") = 1e-10,
        R"(solve(alpha=None, mode=1, *, omega=None, length=1.0, gravity=9.81, samples=201, accuracy=1e-10)

One relative equilibrium of the planar chain by shooting, as `helicoseir solve`.

Give the rotation rate as alpha = omega^2 l / g (dimensionless, 0 < alpha <= 1e4) or as omega in rad/s with
length l (m, default 1) and gravity g (m/s^2, default 9.81). mode: n >= 1 (y has n - 1 sign changes), needs
alpha > alpha_n. samples: shape points equally spaced in s, 2 to 100000. accuracy: relative accuracy y_free
must reach, 0 < accuracy <= 1.
Returns a record: alpha, mode, tau_free, y_free, x_free (per l), t_top, phi_top_deg, top_tension (per mu g l),
residual, newton_iterations; the shape as arrays s, x, y (per l), phi (rad), tension (per mu g l); nodes
(arc length of the zeros of y from the top); si (dict of SI values as `solve --omega --json` prints them)
when omega was given, else None.
Raises InputError (bad input, mode absent at alpha) or ConvergenceError.)");

  m.def("diagram", &diagram, py::arg("modes") = "1-5", py::arg("alpha_max") = 200.0, py::kw_only(),
        py::arg("at") = std::vector<double>{}, py::arg("accuracy") = 1e-10,
        R"(diagram(modes="1-5", alpha_max=200.0, *, at=[], accuracy=1e-10)

The bifurcation diagram, as `helicoseir diagram`: the vertical state with its branch points, the branch of
every mode in `modes` traced by pseudo-arclength continuation to alpha_max, folds, and labelled points.

modes: an int N, a pair (N, M) or the text "N" or "N-M", 1 <= N <= M <= 63. alpha_max: end of every branch,
above alpha_M of the last mode, at most 1e4. at: alpha values of labelled points (UZ), each in
(alpha_N, alpha_max]. accuracy: relative accuracy of a label's y_free.
Returns a record with
  branches: list of records (the vertical state first, mode 0, then the modes ascending), each with mode and
    arrays alpha, tau_free, y_free, x_free, t_top, phi_top_deg, top_tension, step, newton_iterations;
  special_points: list of records with type ("BP", "LP" or "UZ"), mode, the equilibrium's scalars and, for
    UZ points, its shape as arrays s, x, y, phi, tension (empty for BP and LP).
Releases the GIL; Ctrl-C raises KeyboardInterrupt. Raises InputError or ConvergenceError.)");
}

}  // namespace helicoseir::python
