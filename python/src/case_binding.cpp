#include <pybind11/stl.h>

#include <stdexcept>
#include <tuple>
#include <utility>

#include "bindings.hpp"
#include "config/param_table.hpp"
#include "setup/case_info.hpp"

namespace finepack::python {
namespace {

// (key, TOML text) pairs, from the package's conversion of Python values.
using Assignments = std::vector<std::pair<std::string, std::string>>;

Case load(const std::string& path, const Assignments& set, const std::string& origin,
          std::vector<Override> before) {
  for (const auto& [key, value] : set) before.push_back({key, value, origin});
  Case c{path, before, {}};
  c.config = load_case(path, c.overrides);
  return c;
}

}  // namespace

void bind_case(py::module_& m) {
  py::class_<Case>(m, "Case", "A case: the settings of one run (docs/CONFIG.md lists the keys).")
      .def_static(
          "_load",
          [](const std::string& path, const Assignments& set, const std::string& origin) {
            return load(path, set, origin, {});
          },
          py::arg("path"), py::arg("set"), py::arg("origin"))
      .def(
          "_with",
          [](const Case& c, const Assignments& set, const std::string& origin) {
            return load(c.path, set, origin, c.overrides);
          },
          py::arg("set"), py::arg("origin"))
      .def_property_readonly(
          "name", [](const Case& c) { return c.config.name; },
          "The case's name (its `name` key), as summaries and plots show it.")
      .def_property_readonly(
          "source", [](const Case& c) { return c.config.source; },
          "The file the case was read from (\"<default case>\" for the built-in one).")
      .def(
          "info", [](const Case& c) { return to_python(case_info(c.config)); },
          "What `finepack info` prints, as a dict (SI units).")
      .def(
          "to_dict", [](const Case& c) { return to_python(config_to_json(c.config)); },
          "Every key of the resolved case, dotted, with its value.")
      // Pickled as its source, overrides and resolved keys: unpickled (in
      // another process of a pool), it is the same case even where its
      // file has changed since.
      .def(py::pickle(
          [](const Case& c) {
            std::vector<py::tuple> overrides;
            for (const Override& o : c.overrides)
              overrides.push_back(py::make_tuple(o.key, o.value, o.origin));
            return py::make_tuple(c.path, overrides, config_to_json(c.config).dump(),
                                  c.config.source);
          },
          [](const py::tuple& t) {
            if (t.size() != 4) throw std::runtime_error("not a pickled finepack.Case");
            Case c{t[0].cast<std::string>(), {}, {}};
            for (const py::handle o : t[1].cast<py::list>()) {
              const auto [key, value, origin] =
                  o.cast<std::tuple<std::string, std::string, std::string>>();
              c.overrides.push_back({key, value, origin});
            }
            c.config = config_from_json(t[2].cast<std::string>(), t[3].cast<std::string>());
            return c;
          }))
      .def("__repr__", [](const Case& c) {
        return "<finepack.Case '" + c.config.name + "' from " + c.config.source + ">";
      });
}

}  // namespace finepack::python
