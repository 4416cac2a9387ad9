#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "config/config_error.hpp"
#include "core/build_info.hpp"
#include "run/checkpoint.hpp"
#include "run/health_check.hpp"

namespace finepack::python {

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

void bind_errors(py::module_& m) {
  // Bad input: the CLI's message (file, line, key, suggestion).
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  // A run whose state went bad (the health check's diagnosis).
  py::register_exception<NumericalFailure>(m, "NumericalFailure", PyExc_RuntimeError);
  py::register_exception<CheckpointError>(m, "CheckpointError", PyExc_ValueError);
}

}  // namespace finepack::python

PYBIND11_MODULE(_finepack, m) {
  m.doc() = "finepack's engine (the package finepack wraps it; docs/PYTHON.md)";
  finepack::python::bind_errors(m);
  finepack::python::bind_case(m);
  finepack::python::bind_simulation(m);
  finepack::python::bind_analysis(m);
  const finepack::BuildInfo& b = finepack::build_info();
  pybind11::dict build;
  build["version"] = b.version;
  build["commit"] = b.commit;
  build["type"] = b.build_type;
  m.attr("_build") = build;
}
