#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "insertion/overlap_check.hpp"
#include "run/run_case.hpp"

namespace finepack::python {
namespace {

// `finepack analyze` on arrays: the measurements of any packing (positions
// in m, radii in m, box the periodic lengths in m), with the analysis
// settings of `c` (the default case's when none is given).
py::object analyze(const py::array_t<double, py::array::forcecast>& positions,
                   const py::array_t<double, py::array::forcecast>& radii,
                   const std::vector<double>& box, bool floor, const Case* c) {
  if (positions.ndim() != 2 || positions.shape(1) != 3)
    throw py::value_error("positions must be an array of shape (n, 3) (m)");
  if (radii.ndim() != 1 || radii.shape(0) != positions.shape(0))
    throw py::value_error("radii must be an array of shape (n,) (m), one per position");
  if (box.size() != 2 || !(box[0] > 0.0) || !(box[1] > 0.0) || !std::isfinite(box[0]) ||
      !std::isfinite(box[1]))
    throw py::value_error("box must be the periodic lengths (lx, ly) > 0 (m)");
  const CaseConfig config = c ? c->config : load_case("");
  Domain domain;
  domain.lx = box[0];
  domain.ly = box[1];
  domain.floor = floor;
  const auto x = positions.unchecked<2>();
  const auto r = radii.unchecked<1>();
  Particles p;
  p.reserve(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    const Vec3 xi{x(i, 0), x(i, 1), x(i, 2)};
    if (!(r(i) > 0.0) || !std::isfinite(r(i)) || !std::isfinite(xi.x) || !std::isfinite(xi.y) ||
        !std::isfinite(xi.z))
      throw py::value_error("row " + std::to_string(i) +
                            ": positions must be finite and radii finite and > 0");
    p.add(r(i), config.material.density, xi);
  }
  // What a Simulation refuses, this refuses too (a list's rule).
  if (const auto i = find_floor_penetration(p.position, p.radius, domain,
                                            config.insertion.overlap_tolerance)) {
    throw py::value_error(fmt::format(
        "row {}: the sphere reaches below the floor at z = 0 (z = {} m, radius {} m); pass "
        "floor=False for a packing without one",
        *i, p.position[*i].z, p.radius[*i]));
  }
  nlohmann::json s = analyze_state(p, domain, nullptr, config, {});
  s["n_particles"] = p.size();
  s["box_lengths"] = box;
  return to_python(s);
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("analyze", &analyze, py::arg("positions"), py::arg("radii"), py::arg("box"),
        py::arg("floor") = true, py::arg("case") = nullptr,
        "Measures a packing from any code: porosity (box, bulk, below the surface), "
        "coordination, sizes, as summary.json has them (SI units; docs/OUTPUTS.md).");
}

}  // namespace finepack::python
