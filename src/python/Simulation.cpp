// simulate: the damped rotating-frame dynamics, as `helicoseir simulate`, with the history and the
// trajectory as arrays instead of files.
#include <optional>
#include <string>

#include "chain/PaperCases.hpp"
#include "common/Stiffness.hpp"
#include "dynamics/Simulation.hpp"
#include "python/Bindings.hpp"
#include "python/Input.hpp"
#include "report/RunLimits.hpp"
#include "report/SimulationReport.hpp"

namespace helicoseir::python {

namespace {

using namespace pybind11::literals;

// The keywords of `simulate` besides the rotation rate, in the command line's units (s, 1/s) and meaning
// (ea dimensionless unless density is given, common/Stiffness.hpp).
struct RunKeywords {
  long long mode;
  double time, damping;
  long long elements;
  std::optional<double> perturb;
  StiffnessInput stiffness;
};

dynamics::ChainSimulationOptions run_options(const RunKeywords& k, double alpha, const PhysicalScales& s) {
  dynamics::ChainSimulationOptions r;
  r.mode = integer_in("--mode", k.mode, 1, 1000);
  r.duration = number_from_to("--time", k.time, 0.01, 1000.0, "0.01 to 1000 s");
  r.damping = number_from_to("--damping", k.damping, 0.0, 1000.0, "0 to 1000 1/s");
  r.elements = integer_in("--elements", k.elements, 2, 2000);
  if (k.perturb) r.perturbation = number_from_to("--perturb", *k.perturb, -0.5, 0.5, "-0.5 to 0.5 (a fraction of l)");
  // As the command line: the paper's chain unless given, only EA / (mu g l) enters the motion.
  check_stiffness_keywords(k.stiffness);
  r.cable.density = k.stiffness.density.value_or(chain::kPaperChain.density);
  r.cable.axial_stiffness = k.stiffness.axial_newtons(r.cable.density, s, chain::kPaperChain.axial_stiffness);
  r.cable.length = s.length;
  r.cable.bending_stiffness = 0.0;
  r.cable.gravity = s.gravity;
  r.cable.omega = s.omega_from_alpha(alpha);
  report::check_stiffness(r.cable);
  r.cable.validate();
  r.sample_interval = 0.01;  // s between history samples, as the command line's
  report::check_work(r);
  dynamics::validate(r);
  return r;
}

using Sample = dynamics::ChainSample;
using Configuration = dynamics::ChainConfiguration;

// The kept configurations' node positions: an array (configuration, node, coordinate).
py::array node_positions(const dynamics::ChainSimulation& r) {
  const auto nodes = static_cast<py::ssize_t>(r.model->elements() + 1);  // node_positions: one per element end
  py::array_t<double> a({static_cast<py::ssize_t>(r.configurations.size()), nodes, py::ssize_t{2}});
  auto out = a.mutable_unchecked<3>();
  for (py::ssize_t c = 0; c < out.shape(0); ++c) {
    const auto points = r.model->node_positions(r.configurations[static_cast<std::size_t>(c)].q);
    for (py::ssize_t i = 0; i < nodes; ++i) {
      for (py::ssize_t k = 0; k < 2; ++k) out(c, i, k) = points[static_cast<std::size_t>(i)][k];
    }
  }
  return a;
}

py::object result_record(const dynamics::ChainSimulationOptions& run, const dynamics::ChainSimulation& r) {
  const auto& h = r.samples;
  const auto history = record(py::dict("t"_a = column(h, [](const Sample& p) { return p.t; }),
                                       "energy"_a = column(h, [](const Sample& p) { return p.energy; }),
                                       "x_free"_a = column(h, [](const Sample& p) { return p.x_free; }),
                                       "y_free"_a = column(h, [](const Sample& p) { return p.y_free; }),
                                       "unstable_amplitude"_a =
                                           column(h, [](const Sample& p) { return p.unstable_amplitude; })));
  const auto trajectory = record(
      py::dict("t"_a = column(r.configurations, [](const Configuration& c) { return c.t; }),
               "positions"_a = node_positions(r)));
  return record(py::dict("history"_a = history, "trajectory"_a = trajectory,
                         "summary"_a = from_json(report::simulation_summary(run, r)),
                         "timing"_a = from_json(report::timing_summary(run.duration, r.wall_seconds, r.setup_seconds))));
}

py::object simulate(std::optional<double> alpha, long long mode, std::optional<double> omega, double time,
                    double length, double gravity, double damping, long long elements, std::optional<double> perturb,
                    std::optional<double> density, std::optional<double> ea) {
  const PhysicalScales s = scales(length, gravity);
  const double a = rotation_alpha(alpha, omega, s);
  const RunKeywords k{mode, time, damping, elements, perturb, {.ea = ea, .ei = {}, .density = density}};
  const dynamics::ChainSimulationOptions run = run_options(k, a, s);
  dynamics::ChainSimulation r;
  {
    const py::gil_scoped_release released;
    r = dynamics::simulate_chain(run, [](double, long) { check_interrupt(); });
  }
  return result_record(run, r);
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def("simulate", &simulate, py::arg("alpha") = py::none(), py::arg("mode") = 2, py::kw_only(),
        py::arg("omega") = py::none(), py::arg("time"), py::arg("length") = 1.0, py::arg("gravity") = 9.81,
        py::arg("damping") = chain::kPaperChain.damping, py::arg("elements") = 32, py::arg("perturb") = py::none(),
        py::arg("density") = py::none(), py::arg("ea") = py::none(),
        R"(simulate(alpha=None, mode=2, *, omega=None, time, length=1.0, gravity=9.81, damping=10.0, elements=32,
         perturb=None, density=None, ea=None)

The damped rotating-frame dynamics of the ANCF chain started at equilibrium form `mode`, as
`helicoseir simulate` (paper Figs. 4 and 5), in SI units: the chain of length l (m) under gravity g (m/s^2)
turning at omega (rad/s), or at alpha = omega^2 l / g.

time: simulated time in s, 0.01 to 1000 (required). mode: start form, 1 to 1000, needs alpha > alpha_n.
damping: Rayleigh gamma in 1/s, 0 to 1000. elements: 2 to 2000. perturb: start at the discrete equilibrium
displaced by perturb * l along the most unstable eigenvector, -0.5 to 0.5 (0: exactly the equilibrium;
None: the shooting shape, the paper's start). ea: EA/(mu g l),
dimensionless, or EA in N with density (mu in kg/m, > 0); default the paper's steel chain (EA = 1e5 N,
mu = 0.0785 kg/m); EA / (mu g l) must lie in 10 to 1e9.
Returns a record with
  history: arrays t (s), energy (J), x_free, y_free (m), unstable_amplitude (per l), every 0.01 s;
  trajectory: t (s) and positions, an array (time, node, (x, y)) in m of the configurations kept (the
    same ones as trajectory.csv);
  summary: dict, the command's summary.json;
  timing: dict, its timing.json (wall_seconds, setup_seconds, real_time_factor: they differ between runs).
Releases the GIL; Ctrl-C raises KeyboardInterrupt. Raises InputError, or ConvergenceError (statics, step cap).)");
}

}  // namespace helicoseir::python
