// Rolling friction torque, MODEL.md section 5 (paper eq. 11):
//   Tr = -mu_r R |Fn| w/|w|
// [choice] capped so that it never reverses w within one step.
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace finepack::laws {

// Torque opposing w of magnitude min(magnitude, cap): `magnitude` is
// mu_r R sum|Fn| (already summed over the contacts that act on w), `cap` is
// I |w| / dt, the torque that brings w to rest in one step.
inline Vec3 rolling_torque(const Vec3& w, double magnitude, double inertia, double dt) {
  if (magnitude <= 0.0) return Vec3{};  // first: most spheres of a dilute fall
  const double w_len = norm(w);
  if (w_len == 0.0) return Vec3{};
  const double cap = inertia * w_len / dt;
  return w * (-(magnitude < cap ? magnitude : cap) / w_len);  // not fmin: a libm call
}

}  // namespace finepack::laws
