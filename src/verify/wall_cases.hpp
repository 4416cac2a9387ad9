// The wall families' cases (walls.cpp, mesh_walls.cpp): one sphere in a
// periodic box without the floor, its walls given as [[walls]] sections.
#pragma once

#include <string>

#include "verify/list_case.hpp"

namespace finepack::verify {

// Without gravity or vdW unless the case sets them.
inline ListCase one_sphere(const std::string& name, double side) {
  ListCase lc(name, side, side, false);
  lc.set("forces.gravity", false).set("forces.vdw", false).set("forces.vdw_floor", false);
  return lc;
}

// Elastic (no damping, friction or rolling friction), at the automatic
// step, for three contact durations t_c (s): an impact against Hertz's.
inline ListCase elastic_impact_case(const std::string& name, double side, double t_c) {
  ListCase lc = one_sphere(name, side);
  lc.set("forces.damping", false)
      .set("forces.tangential", false)
      .set("forces.rolling", false)
      .set("run.dt", std::string("\"auto\""))
      .set("run.end_time", 3.0 * t_c)
      .set("output.energy_interval", 3.0 * t_c);
  return lc;
}

}  // namespace finepack::verify
