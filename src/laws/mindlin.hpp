// Mindlin-Deresiewicz tangential force with history, docs/PHYSICS.md
// section 3 (paper eqs. 6-9). The history is the tangential displacement xi
// of the contact, kept per contact while it touches.
//
// One step of the law, in stages (the stepping kernel runs each stage over
// a block of pairs in a loop of its own, the reference path one after the
// other for one contact):
//   1. turn xi into the tangent plane of the current normal n, keeping its
//      length: xi' = (xi - (xi.n) n) keep_length(c), c = (xi.n)^2 / |xi|^2;
//   2. advance it: xi'' = xi' + v_t dt;
//   3. cap it at xi_max = slip_ratio xi_n (cap_history): beyond, the
//      contact slides and |xi| stops growing;
//   4. the force, eq. 6: Ft = -mu |Fn| [1 - (1 - |xi|/xi_max)^{3/2}] xi/|xi|.
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace finepack::laws {

// Stage 1. Largest c for which keep_length uses its series.
inline constexpr double kTiltSeries = 1e-4;

// keep_length(c) = |xi| / |xi - (xi.n) n| = (1 - c)^(-1/2), c the squared
// sine of the angle n turned through since the last step (about
// (v_t dt / R)^2: 1e-11 in a packing, 1e-7 in a 0.1 m/s impact). Below
// kTiltSeries the series to c^3 is exact to rounding (error 35/128 c^4 <
// 3e-17). Which form a contact gets depends on its own c only.
inline double keep_length_series(double c) { return 1.0 + c * (0.5 + c * (0.375 + c * 0.3125)); }
inline double keep_length_exact(double c) { return c < 1.0 ? 1.0 / std::sqrt(c < 1.0 ? 1.0 - c : 1.0) : 0.0; }
// old2 = |xi|^2; no history (old2 = 0) keeps nothing.
inline double keep_length(double c, double old2) {
  return old2 > 0.0 ? (c < kTiltSeries ? keep_length_series(c) : keep_length_exact(c)) : 0.0;
}

// Stage 3: for the advanced xi (|xi|^2 = len2), the factor that caps it
// (xi_max / |xi| beyond xi_max, else 1), and what stage 4 needs of the
// capped xi: slack = 1 - |xi| / xi_max and inv_len = 1 / |xi| (0 for xi = 0
// or xi_max = 0). One division serves 1/|xi| and 1/xi_max.
struct HistoryCap {
  double scale, slack, inv_len;
};
inline HistoryCap cap_history(double len2, double xi_max) {
  const double len = std::sqrt(len2);
  const double len_xi_max = len * xi_max;
  const double inv_div = 1.0 / (len_xi_max > 0.0 ? len_xi_max : 1.0);
  const double inv = len_xi_max > 0.0 ? inv_div : 0.0;  // 1 / (|xi| xi_max)
  const bool capped = len2 > xi_max * xi_max;
  return {capped ? xi_max * xi_max * inv : 1.0, capped ? 0.0 : 1.0 - len2 * inv, capped ? len * inv : xi_max * inv};
}

// The contact slides: the advanced |xi| reached xi_max (to rounding).
inline bool sliding(double len2, double xi_max) { return len2 >= xi_max * xi_max * (1.0 - 1e-12); }

// Stage 4: Ft = xi mindlin_factor, xi the capped displacement.
inline double mindlin_factor(double mu, double fn, const HistoryCap& cap) {
  const double mobilised = 1.0 - cap.slack * std::sqrt(cap.slack);  // 1 - s^{3/2} without pow
  return -mu * fn * mobilised * cap.inv_len;
}

// The stages for one contact, on vectors (the reference path and the floor).
// inv_old2: 1 / |xi|^2 (any value where xi = 0).
inline Vec3 rotate_into_plane(const Vec3& xi, const Vec3& n, double inv_old2) {
  const double sn = dot(xi, n);
  const Vec3 t = xi - sn * n;
  return t * keep_length(sn * sn * inv_old2, norm2(xi));
}
inline Vec3 rotate_into_plane(const Vec3& xi, const Vec3& n) {
  const double old2 = norm2(xi);
  return rotate_into_plane(xi, n, old2 > 0.0 ? 1.0 / old2 : 0.0);
}

// Stages 2-4 for one contact: advances `xi` (rotated) by v_t dt, caps it,
// returns the force.
inline Vec3 advance_and_force(Vec3& xi, const Vec3& v_t, double dt, double xi_max, double mu, double fn,
                              bool& is_sliding) {
  const Vec3 advanced = xi + v_t * dt;
  const double len2 = norm2(advanced);
  const HistoryCap cap = cap_history(len2, xi_max);
  is_sliding = sliding(len2, xi_max);
  xi = advanced * cap.scale;
  return xi * mindlin_factor(mu, fn, cap);
}

// One step of the history alone: rotate, advance, cap.
inline Vec3 advance_displacement(const Vec3& xi, const Vec3& n, const Vec3& v_t, double dt, double xi_max) {
  const Vec3 advanced = rotate_into_plane(xi, n) + v_t * dt;
  return advanced * cap_history(norm2(advanced), xi_max).scale;
}

// Eq. 6 for a displacement already within xi_max.
inline Vec3 mindlin_force(double mu, double fn, const Vec3& xi, double xi_max) {
  const HistoryCap cap = cap_history(norm2(xi), xi_max);
  return xi * cap.scale * mindlin_factor(mu, fn, cap);
}

}  // namespace finepack::laws
