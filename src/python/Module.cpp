// The helicoseir Python module: the commands' library calls with numpy arrays in place of files and text.
#include "common/Errors.hpp"
#include "python/Bindings.hpp"

PYBIND11_MODULE(helicoseir, m) {
  namespace py = pybind11;
  m.doc() = R"(helicoseir: equilibria, bifurcations, stability and dynamics of the rotating heavy chain.

The functions mirror the command line's commands (critical, solve, diagram, stability, simulate) with the
same defaults, validation and numbers, and return records (attribute access) of numpy arrays. Dimensionless
alpha = omega^2 l / g, lengths per l, tensions per mu g l, or SI keywords omega, length, gravity.
Bad input raises InputError (a ValueError) with the command line's message; a numerical failure raises
ConvergenceError (a RuntimeError) with its diagnosis.)";
  m.attr("__version__") = HELICOSEIR_VERSION;
  // Each docstring opens with its signature as a user calls it (None for the optional keywords, not
  // pybind11's C++ types); pybind11's own would print it a second time.
  py::options options;
  options.disable_function_signatures();
  py::register_exception<helicoseir::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<helicoseir::ConvergenceError>(m, "ConvergenceError", PyExc_RuntimeError);
  helicoseir::python::bind_equilibria(m);
  helicoseir::python::bind_stability(m);
  helicoseir::python::bind_simulation(m);
}
