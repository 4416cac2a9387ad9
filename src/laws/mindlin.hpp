// Mindlin-Deresiewicz tangential force with history, docs/PHYSICS.md
// section 3 (paper eqs. 6-9). The history is the contact's tangential
// displacement xi_t, called `shear` throughout the code (as in LAMMPS'
// "shear history"), kept per contact while it touches; its limit xi_max is
// `shear_max`.
//
// One step of the law, in stages (the stepping kernel runs each stage over
// a block of pairs in a loop of its own, the reference path one after the
// other for one contact; model/pair_evaluator.hpp):
//   1. turn the shear s into the tangent plane of the current normal n,
//      keeping its length: s' = (s - (s.n) n) keep_length(c), c = (s.n)^2 / |s|^2;
//   2. advance it: s'' = s' + v_t dt;
//   3. cap it at shear_max = slip_ratio xi_n (cap_shear): beyond, the
//      contact slides and |s| stops growing;
//   4. the force, eq. 6: Ft = -mu |Fn| [1 - (1 - |s|/shear_max)^{3/2}] s/|s|.
// Every stage is written over lanes L (core/lanes.hpp) with masks M.
#pragma once

#include <cmath>

#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "laws/part.hpp"
#include "laws/switches.hpp"

namespace finepack::laws {

// Stage 1. Largest c for which keep_length uses its series.
inline constexpr double kTiltSeries = 1e-4;

// keep_length(c) = |s| / |s - (s.n) n| = (1 - c)^(-1/2), c the squared
// sine of the angle n turned through since the last step (about
// (v_t dt / R)^2: 1e-11 in a packing, 1e-7 in a 0.1 m/s impact). Below
// kTiltSeries the series to c^3 is exact to rounding (error 35/128 c^4 <
// 3e-17). Which form a contact gets depends on its own c only.
template <class L>
inline L keep_length_series(L c) {
  return 1.0 + c * (0.5 + c * (0.375 + c * 0.3125));
}
template <class L>
inline L keep_length_exact(L c) {
  const auto below_one = lanes::less(c, lanes::broadcast(1.0, c));
  return lanes::select(
      below_one, 1.0 / lanes::sqrt(lanes::select(below_one, 1.0 - c, lanes::broadcast(1.0, c))),
      L{});
}
// old2 = |shear|^2; no history (old2 = 0) keeps nothing.
template <class L>
inline L keep_length(L c, L old2) {
  return lanes::select(lanes::less(L{}, old2),
                       lanes::select(lanes::less(c, lanes::broadcast(kTiltSeries, c)),
                                     keep_length_series(c), keep_length_exact(c)),
                       L{});
}

// Stage 3: for the advanced shear (|shear|^2 = len2), the factor that caps it
// (shear_max / |shear| beyond shear_max, else 1), and what stage 4 needs of the
// capped shear: slack = 1 - |shear| / shear_max and inv_len = 1 / |shear| (0 for shear = 0
// or shear_max = 0). One division serves 1/|shear| and 1/shear_max.
template <class L>
struct ShearCapT {
  L scale, slack, inv_len;
};
using ShearCap = ShearCapT<double>;
template <class L>
inline ShearCapT<L> cap_shear(L len2, L shear_max) {
  const L one = lanes::broadcast(1.0, len2);
  const L len = lanes::sqrt(len2);
  const L len_xi_max = len * shear_max;
  const auto positive = lanes::less(L{}, len_xi_max);
  const L inv_div = 1.0 / lanes::select(positive, len_xi_max, one);
  const L inv = lanes::select(positive, inv_div, L{});  // 1 / (|shear| shear_max)
  const auto capped = lanes::less(shear_max * shear_max, len2);
  return {lanes::select(capped, shear_max * shear_max * inv, one),
          lanes::select(capped, L{}, 1.0 - len2 * inv),
          lanes::select(capped, len * inv, shear_max * inv)};
}

// The contact slides: the advanced |shear| reached shear_max (to rounding).
template <class L>
inline auto sliding(L len2, L shear_max) {
  return lanes::at_least(len2, shear_max * shear_max * (1.0 - 1e-12));
}

// Stage 4: Ft = shear mindlin_factor, shear the capped displacement.
template <class L>
inline L mindlin_factor(double mu, L fn, const ShearCapT<L>& cap) {
  const L mobilised = 1.0 - cap.slack * lanes::sqrt(cap.slack);  // 1 - s^{3/2} without pow
  return -mu * fn * mobilised * cap.inv_len;
}

// The stages for one contact on vectors, for the checks.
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

// The part: Mindlin-Deresiewicz friction. Its history is the shear.
struct Mindlin {
  static constexpr std::string_view kName = "mindlin";
  static constexpr std::string_view kSummary = "Mindlin-Deresiewicz friction (eqs. 6-9)";
  static constexpr std::array kKeys{MaterialKey{"friction", "-", "sliding friction mu (eq. 6)",
                                                &Material::friction, Bound::kNonNegative}};

  struct Constants {
    double slip;      // shear_max / xi_n
    double mu;        // sliding friction, or 0 with forces.tangential off
    bool tangential;  // keep a tangential shear
    double dt;        // s, the time over which the shear advances (0: evaluate only)
  };
  static Constants constants(const MaterialPair& m, const LawSwitches& on, double history_dt) {
    return {m.slip_ratio, on.tangential ? m.friction : 0.0, on.tangential, history_dt};
  }
};

}  // namespace finepack::laws
