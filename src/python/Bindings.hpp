#pragma once
// What the binding files share: the conversions from the library's result structs to Python objects
// (records with numpy arrays) and the hook through which long calls notice Ctrl-C.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>  // optional keywords, lists of alpha, the warnings
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shooting/ShootingSolver.hpp"

namespace helicoseir::python {

namespace py = pybind11;

// A Python object with the given attributes (types.SimpleNamespace): `r.alpha`, and a readable repr.
py::object record(const py::dict& fields);

py::array_t<double> array(const std::vector<double>& values);
py::array_t<double> array(const Eigen::VectorXd& values);
// One array of `get(item)` over `items` (a quantity along a branch or a history).
template <class Item, class Get>
py::array_t<double> column(const std::vector<Item>& items, Get get) {
  py::array_t<double> a(static_cast<py::ssize_t>(items.size()));
  auto out = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < out.shape(0); ++i) out(i) = get(items[static_cast<std::size_t>(i)]);
  return a;
}
// A matrix as a 2-D numpy array (a copy: the struct it came from does not outlive the call).
py::array matrix(const Eigen::MatrixXd& m);
py::array matrix(const Eigen::MatrixXcd& m);

// The JSON the command line prints for a result, as Python dicts and lists (json.loads of its text), for
// the parts a script reads as the command line shows them (SI values, a simulation's summary).
py::object from_json(const nlohmann::ordered_json& j);

// An equilibrium's scalars (the names of `solve --json`) and its shape as arrays s, x, y, phi, tension.
py::dict equilibrium_fields(const shooting::Equilibrium& e);

// Called by the library's progress hooks while the GIL is released: takes the GIL, lets Python handle
// pending signals and, when a handler raised (Ctrl-C: KeyboardInterrupt), throws that exception through
// the library, which catches only its own errors, so that the call ends with it and nothing is kept.
void check_interrupt();

void bind_equilibria(py::module_& m);
void bind_stability(py::module_& m);
void bind_simulation(py::module_& m);

}  // namespace helicoseir::python
