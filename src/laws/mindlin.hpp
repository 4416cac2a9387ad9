// Mindlin-Deresiewicz tangential force with history, docs/PHYSICS.md
// section 3 (paper eqs. 6-9). The history is the contact's tangential
// displacement xi_t, called `shear` throughout the code (as in LAMMPS'
// "shear history"), kept per contact while it touches; its limit xi_max is
// `shear_max`.
//
// One step of the law, in stages (the stepping kernel runs each stage over
// a block of pairs in a loop of its own, the reference path one after the
// other for one contact):
//   1. turn the shear s into the tangent plane of the current normal n,
//      keeping its length: s' = (s - (s.n) n) keep_length(c), c = (s.n)^2 / |s|^2;
//   2. advance it: s'' = s' + v_t dt;
//   3. cap it at shear_max = slip_ratio xi_n (cap_shear): beyond, the
//      contact slides and |s| stops growing;
//   4. the force, eq. 6: Ft = -mu |Fn| [1 - (1 - |s|/shear_max)^{3/2}] s/|s|.
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace finepack::laws {

// Stage 1. Largest c for which keep_length uses its series.
inline constexpr double kTiltSeries = 1e-4;

// keep_length(c) = |s| / |s - (s.n) n| = (1 - c)^(-1/2), c the squared
// sine of the angle n turned through since the last step (about
// (v_t dt / R)^2: 1e-11 in a packing, 1e-7 in a 0.1 m/s impact). Below
// kTiltSeries the series to c^3 is exact to rounding (error 35/128 c^4 <
// 3e-17). Which form a contact gets depends on its own c only.
inline double keep_length_series(double c) { return 1.0 + c * (0.5 + c * (0.375 + c * 0.3125)); }
inline double keep_length_exact(double c) {
  return c < 1.0 ? 1.0 / std::sqrt(c < 1.0 ? 1.0 - c : 1.0) : 0.0;
}
// old2 = |shear|^2; no history (old2 = 0) keeps nothing.
inline double keep_length(double c, double old2) {
  return old2 > 0.0 ? (c < kTiltSeries ? keep_length_series(c) : keep_length_exact(c)) : 0.0;
}

// Stage 3: for the advanced shear (|shear|^2 = len2), the factor that caps it
// (shear_max / |shear| beyond shear_max, else 1), and what stage 4 needs of the
// capped shear: slack = 1 - |shear| / shear_max and inv_len = 1 / |shear| (0 for shear = 0
// or shear_max = 0). One division serves 1/|shear| and 1/shear_max.
struct ShearCap {
  double scale, slack, inv_len;
};
inline ShearCap cap_shear(double len2, double shear_max) {
  const double len = std::sqrt(len2);
  const double len_xi_max = len * shear_max;
  const double inv_div = 1.0 / (len_xi_max > 0.0 ? len_xi_max : 1.0);
  const double inv = len_xi_max > 0.0 ? inv_div : 0.0;  // 1 / (|shear| shear_max)
  const bool capped = len2 > shear_max * shear_max;
  return {capped ? shear_max * shear_max * inv : 1.0, capped ? 0.0 : 1.0 - len2 * inv,
          capped ? len * inv : shear_max * inv};
}

// The contact slides: the advanced |shear| reached shear_max (to rounding).
inline bool sliding(double len2, double shear_max) {
  return len2 >= shear_max * shear_max * (1.0 - 1e-12);
}

// Stage 4: Ft = shear mindlin_factor, shear the capped displacement.
inline double mindlin_factor(double mu, double fn, const ShearCap& cap) {
  const double mobilised = 1.0 - cap.slack * std::sqrt(cap.slack);  // 1 - s^{3/2} without pow
  return -mu * fn * mobilised * cap.inv_len;
}

// The stages for one contact, on vectors (the reference path and the floor).
// inv_old2: 1 / |shear|^2 (any value where shear = 0).
inline Vec3 rotate_into_plane(const Vec3& shear, const Vec3& n, double inv_old2) {
  const double sn = dot(shear, n);
  const Vec3 t = shear - sn * n;
  return t * keep_length(sn * sn * inv_old2, norm2(shear));
}
inline Vec3 rotate_into_plane(const Vec3& shear, const Vec3& n) {
  const double old2 = norm2(shear);
  return rotate_into_plane(shear, n, old2 > 0.0 ? 1.0 / old2 : 0.0);
}

// Stages 2-4 for one contact: advances `shear` (rotated) by v_t dt, caps it,
// returns the force.
inline Vec3 advance_and_force(Vec3& shear, const Vec3& v_t, double dt, double shear_max, double mu,
                              double fn, bool& is_sliding) {
  const Vec3 advanced = shear + v_t * dt;
  const double len2 = norm2(advanced);
  const ShearCap cap = cap_shear(len2, shear_max);
  is_sliding = sliding(len2, shear_max);
  shear = advanced * cap.scale;
  return shear * mindlin_factor(mu, fn, cap);
}

// One step of the history alone: rotate, advance, cap.
inline Vec3 advance_displacement(const Vec3& shear, const Vec3& n, const Vec3& v_t, double dt,
                                 double shear_max) {
  const Vec3 advanced = rotate_into_plane(shear, n) + v_t * dt;
  return advanced * cap_shear(norm2(advanced), shear_max).scale;
}

// Eq. 6 for a displacement already within shear_max.
inline Vec3 mindlin_force(double mu, double fn, const Vec3& shear, double shear_max) {
  const ShearCap cap = cap_shear(norm2(shear), shear_max);
  return shear * cap.scale * mindlin_factor(mu, fn, cap);
}

}  // namespace finepack::laws
