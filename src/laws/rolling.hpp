// Rolling friction, docs/PHYSICS.md section 5 (paper eq. 11):
//   Tr = -mu_r R |Fn| w/|w|
// [choice] capped so that it never reverses the spin within one step.
#pragma once

#include <cmath>

#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "laws/part.hpp"
#include "laws/switches.hpp"

namespace finepack::laws {

// Absolute mode: the torque (tx, ty, tz) on a sphere spinning at w,
// opposing w, of magnitude min(magnitude, I |w| / dt): `magnitude` is
// mu_r R sum|Fn| over the sphere's contacts, I |w| / dt the torque that
// stops w in one step. Zero where magnitude <= 0 (no contact) or w = 0.
// L: double, or four spheres' lanes (the closing pass).
template <class L>
inline void rolling_torque(L wx, L wy, L wz, L magnitude, L inertia, double dt, L& tx, L& ty,
                           L& tz) {
  const L zero{};
  const L w_len = lanes::sqrt(wx * wx + wy * wy + wz * wz);
  const auto active =
      lanes::both(lanes::not_at_most(magnitude, zero), lanes::not_equal(w_len, zero));
  const L cap = inertia * w_len / lanes::broadcast(dt, zero);
  const L limited = lanes::select(lanes::less(magnitude, cap), magnitude, cap);
  const L scale = -limited / w_len;
  tx = lanes::select(active, wx * scale, zero);
  ty = lanes::select(active, wy * scale, zero);
  tz = lanes::select(active, wz * scale, zero);
}

inline Vec3 rolling_torque(const Vec3& w, double magnitude, double inertia, double dt) {
  if (magnitude <= 0.0)
    return Vec3{};  // the law's zero without its square root (most of a dilute fall)
  Vec3 t;
  rolling_torque(w.x, w.y, w.z, magnitude, inertia, dt, t.x, t.y, t.z);
  return t;
}

// Relative mode, per contact: the torque per unit radius q on the pair's
// relative spin w_rel = w_i - w_j (on i: -R_i q, on j: +R_j q), of
// magnitude mu_r |Fn|, scaled down where it would reverse w_rel within one
// step. ii, ij: moments of inertia (ij = 0 for the floor, which does not spin).
inline Vec3 relative_rolling_per_radius(double mu_r, double fn, double dt, const Vec3& w_rel,
                                        double ri, double ii, double rj, double ij) {
  const double w = norm(w_rel);
  if (w == 0.0 || fn <= 0.0) return Vec3{};
  const double per_radius = mu_r * fn;
  const double spin_change = dt * per_radius * (ri / ii + (ij > 0.0 ? rj / ij : 0.0));
  const double scale = spin_change > w ? w / spin_change : 1.0;
  return w_rel * (per_radius * scale / w);
}

inline constexpr MaterialKey kRollingFrictionKey{"rolling_friction", "-",
                                                 "rolling friction mu_r (eq. 11)",
                                                 &Material::rolling_friction, Bound::kNonNegative};

// The parts. Absolute: on each sphere, from its spin and the sum of its
// contacts' loads (the closing pass); relative: per contact, from the
// pair's relative spin (with the pair's terms). Both read mu_r.
struct RollingFriction {
  static constexpr std::array kKeys{kRollingFrictionKey};
  struct Constants {
    double mu_r;  // rolling friction
  };
  static Constants constants(const MaterialPair& m) { return {m.rolling_friction}; }
};

struct AbsoluteRolling : RollingFriction {
  static constexpr std::string_view kName = "absolute";
  static constexpr std::string_view kSummary = "the paper: w_i";
  static constexpr bool kPerContact = false;
};

struct RelativeRolling : RollingFriction {
  static constexpr std::string_view kName = "relative";
  static constexpr std::string_view kSummary = "w_i - w_j";
  static constexpr bool kPerContact = true;
};

}  // namespace finepack::laws
