// The cases the adhesive normal laws' families (JKR, DMT) share: a sphere
// that comes to rest on the floor, and two spheres head-on as in the LAMMPS
// references (docs/verification/lammps_jkr, lammps_dmt), under the normal
// law `law` with work of adhesion w, without Hamaker's attraction.
#pragma once

#include <string>

#include "verify/family.hpp"
#include "verify/impact_case.hpp"

namespace finepack::verify {

// The overlap (m) at which a sphere of `radius` set on the floor stops,
// after 2 ms of damping.
double resting_overlap(const Context& ctx, const std::string& law, double w, double radius);

// Two spheres of 25 um head-on at relative speed v, no damping, no
// friction, dt = 1e-9 s, for 30 us.
ImpactResult adhesive_head_on(const Context& ctx, const std::string& law, double w, double v);

}  // namespace finepack::verify
