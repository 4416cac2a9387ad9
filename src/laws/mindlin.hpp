// Mindlin-Deresiewicz tangential force with history, MODEL.md section 3
// (paper eqs. 6-9).
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace finepack::laws {

// [choice] Rotates the stored tangential displacement into the tangent plane
// of the current normal n (unit), keeping its length, so that a rigid
// rotation of the contact creates no force.
inline Vec3 rotate_into_plane(const Vec3& xi, const Vec3& n) {
  const double old_len2 = norm2(xi);
  if (old_len2 == 0.0) return xi;
  Vec3 t = xi - dot(xi, n) * n;
  const double new_len2 = norm2(t);
  if (new_len2 == 0.0) return Vec3{};
  // Already in the plane (the floor's history always is: its normal never
  // turns): for finite lengths the factor below is sqrt(1) = 1 exactly, so
  // skipping its square root and division changes no bit.
  if (new_len2 == old_len2) return t;
  return t * std::sqrt(old_len2 / new_len2);
}

// One step of the history: xi <- rotate(xi) + v_t dt, then |xi| <= xi_max
// (beyond xi_max the contact slides and |xi| stops growing).
inline Vec3 advance_displacement(const Vec3& xi, const Vec3& n, const Vec3& v_t, double dt,
                                 double xi_max) {
  Vec3 next = rotate_into_plane(xi, n) + v_t * dt;
  const double len2 = norm2(next);
  if (len2 > xi_max * xi_max) next *= xi_max / std::sqrt(len2);
  return next;
}

// Eq. 6: Ft = -mu |Fn| [1 - (1 - min(|xi|, xi_max)/xi_max)^{3/2}] xi/|xi|.
inline Vec3 mindlin_force(double mu, double fn, const Vec3& xi, double xi_max) {
  const double len = norm(xi);
  if (len == 0.0 || xi_max <= 0.0) return Vec3{};
  // A select, not std::fmin (a library call here): both are >= 0 and finite.
  const double s = 1.0 - (len < xi_max ? len : xi_max) / xi_max;  // in [0, 1]
  const double mobilised = 1.0 - s * std::sqrt(s);          // s^{3/2} without pow
  return xi * (-mu * fn * mobilised / len);
}

}  // namespace finepack::laws
