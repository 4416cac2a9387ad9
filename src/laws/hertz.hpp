// Viscoelastic Hertz normal force, docs/PHYSICS.md section 2 (paper eq. 5):
//   Fn = E sqrt(R xi) ((2/3) xi - gamma v_n)
// a signed magnitude along n (positive pushes i away from j), clamped at
// zero. The closed forms, then the part (`Hertz`) that the contact model
// composes.
#pragma once

#include <cmath>

#include "core/lanes.hpp"
#include "laws/part.hpp"
#include "laws/switches.hpp"

namespace finepack::laws {

// The one test of contact, for sphere pairs and walls alike: the surfaces
// overlap (overlap = R_i + R_j - r, or R - the gap at a wall).
template <class L>
inline auto touching(L overlap) {
  return lanes::less(L{}, overlap);
}

// modulus: E = Y/(1-sigma^2); r_eff: R; overlap: xi_n >= 0 (0 gives 0);
// vn: v_ij . n_ij (negative while approaching); gamma: damping time (0
// switches it off). Unclamped: negative where damping outweighs elasticity.
template <class L>
inline L hertz_force(double modulus, L r_eff, L overlap, L vn, double gamma) {
  return modulus * lanes::sqrt(r_eff * overlap) * ((2.0 / 3.0) * overlap - gamma * vn);
}

// [choice] The contact force never pulls (docs/PHYSICS.md section 2).
template <class L>
inline L clamp_repulsive(L force) {
  return lanes::select(lanes::less(L{}, force), force, L{});
}

struct NormalForce {
  double magnitude = 0.0;  // N, >= 0 after the clamp
  bool clamped = false;    // damping would have made the contact attractive
};

inline NormalForce hertz_normal(double modulus, double r_eff, double overlap, double vn,
                                double gamma) {
  const double raw = hertz_force(modulus, r_eff, overlap, vn, gamma);
  return {clamp_repulsive(raw), raw < 0.0};
}

// Normal contact stiffness dFn/dxi of the elastic part: E sqrt(R xi).
inline double hertz_stiffness(double modulus, double r_eff, double overlap) {
  return modulus * std::sqrt(r_eff * overlap);
}

// Elastic energy stored at overlap xi: (4/15) E sqrt(R) xi^{5/2}.
inline double hertz_energy(double modulus, double r_eff, double overlap) {
  return (4.0 / 15.0) * modulus * std::sqrt(r_eff * overlap) * overlap * overlap;
}

// Hertz collision duration of two spheres with effective radius r_eff and
// effective mass m_eff at normal impact speed v (Johnson 1985):
// 2.868 (m_eff^2 / (r_eff E*^2 v))^{1/5} with E* = E/2 for eq. 5.
inline double hertz_collision_time(double modulus, double r_eff, double m_eff, double v) {
  const double e_star = 0.5 * modulus;
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

// The damping time of eq. 5, read by every normal part.
inline constexpr MaterialKey kDampingKey{"damping", "s", "normal damping gamma (eq. 5)",
                                         &Material::damping, Bound::kNonNegative};

// The part: Hertz's contact with viscous damping, clamped so that it never
// pulls. No reach beyond touching, no history.
struct Hertz {
  static constexpr std::string_view kName = "hertz";
  static constexpr std::string_view kSummary = "the paper, eq. 5";
  static constexpr bool kAdhesive = false;  // holds no adhesion of its own
  // A contact may hold at a negative overlap once formed (the contact flag).
  static constexpr bool kHoldsPastTouching = false;
  static constexpr std::array kKeys{kDampingKey};

  struct Constants {
    double modulus;  // E of the pair, Pa (0: forces.normal off)
    double gamma;    // damping time, s (0: forces.damping off)
  };
  static Constants constants(const MaterialPair& m, const LawSwitches& on) {
    return {on.normal ? m.modulus : 0.0, on.damping ? m.damping : 0.0};
  }
  // m: how far beyond touching a contact of effective radius r_eff can act.
  static double reach(const Constants& /*c*/, double /*r_eff*/) { return 0.0; }
  // N: the pull it takes to part a contact of effective radius r_eff.
  static double pull_off(const Constants& /*c*/, double /*r_eff*/) { return 0.0; }
  static void time_scales(const Constants& c, const PairScale& p, TimeScales& out) {
    out.push_back({"Hertz collision time",
                   hertz_collision_time(c.modulus, p.r_eff, p.m_eff, p.impact_speed), 50.0});
  }

  template <class L, class M>
  static M in_contact(const Constants& /*c*/, L overlap, L /*r_eff*/, M /*was_contact*/) {
    return touching(overlap);
  }
  // The terms of a contact (touching) at this overlap and normal velocity
  // vn of the contact point: the clamped force, which is also the load,
  // and the overlap, Mindlin's slip overlap.
  template <class L, class M>
  static NormalTerms<L, M> terms(const Constants& c, M contact, L overlap, L r_eff, L vn) {
    const L ov = lanes::select(contact, overlap, L{});
    const L raw = hertz_force(c.modulus, r_eff, ov, vn, c.gamma);
    const L force = clamp_repulsive(raw);
    return {force, force, ov, lanes::both(contact, lanes::less(raw, L{})), L{}};
  }
};

}  // namespace finepack::laws
