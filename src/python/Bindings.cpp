#include "python/Bindings.hpp"

#include <complex>

#include "report/Json.hpp"

namespace helicoseir::python {

py::object record(const py::dict& fields) { return py::module_::import("types").attr("SimpleNamespace")(**fields); }

py::array_t<double> array(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::array_t<double> array(const Eigen::VectorXd& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

namespace {
template <class Scalar>
py::array copied_matrix(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& m) {
  py::array_t<Scalar> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto out = a.template mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j);
  }
  return a;
}
}  // namespace

py::array matrix(const Eigen::MatrixXd& m) { return copied_matrix(m); }
py::array matrix(const Eigen::MatrixXcd& m) { return copied_matrix(m); }

py::object from_json(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::dict equilibrium_fields(const shooting::Equilibrium& e) {
  using Sample = shooting::ShapeSample;
  py::dict d;
  d["alpha"] = e.alpha;
  d["mode"] = e.mode;
  d["tau_free"] = e.tau_free;
  d["y_free"] = e.y_free;
  d["x_free"] = e.x_free;
  d["t_top"] = e.t_top;
  d["phi_top_deg"] = e.phi_top_deg;
  d["top_tension"] = e.top_tension;
  d["residual"] = e.residual;
  d["newton_iterations"] = e.newton_iterations;
  d["s"] = column(e.shape, [](const Sample& p) { return p.s; });
  d["x"] = column(e.shape, [](const Sample& p) { return p.x; });
  d["y"] = column(e.shape, [](const Sample& p) { return p.y; });
  d["phi"] = column(e.shape, [](const Sample& p) { return p.phi; });
  d["tension"] = column(e.shape, [](const Sample& p) { return p.tension; });
  return d;
}

void check_interrupt() {
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace helicoseir::python
