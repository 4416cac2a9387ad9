// JKR adhesion (Johnson, Kendall & Roberts 1971), docs/PHYSICS.md section 2:
// the normal force of two elastic spheres whose surfaces adhere with work of
// adhesion w (J/m^2), in place of Hertz. With E* = E/2 (E = Y/(1-sigma^2)
// of eq. 5, so that w = 0 gives back Hertz) and R* the effective radius,
// the contact radius a and the overlap delta are related by
//   delta = a^2/R* - sqrt(2 pi w a / E*)
// and the elastic force (positive pushes apart) is
//   F = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3).
// A contact forms when the surfaces touch (delta > 0) and holds, at negative
// overlap too, down to the break overlap delta_b, where the pull reaches the
// pull-off force 3/2 pi w R* (a = a0 / 4^(1/3), a0 the contact radius at zero
// load): delta_b = -(3 pi^2 w^2 R* / (64 E*^2))^(1/3).
// [choice] This is where LAMMPS' granular jkr breaks a contact, so that the
// two codes can be compared (docs/verification/lammps_jkr). The end of the
// stable branch under a fixed separation lies further out, at
// -(3/4) (pi^2 w^2 R* / E*^2)^(1/3), 2.08 times as far; a contact broken
// there loses about twice the energy per collision.
#pragma once

#include <cmath>
#include <numbers>

#include "core/lanes.hpp"
#include "laws/hertz.hpp"
#include "laws/part.hpp"

namespace finepack::laws {

// E* of a pair, from its modulus E of eq. 5 (E = Y/(1-sigma^2) for one material).
inline double jkr_modulus(double modulus) { return 0.5 * modulus; }

// delta_b < 0: the overlap below which a JKR contact breaks.
template <class L>
inline L jkr_break_overlap(double e_star, L r_eff, double w) {
  const double pi = std::numbers::pi;
  return -lanes::cbrt(3.0 * pi * pi * w * w * r_eff / (64.0 * e_star * e_star));
}

// The pull-off force, 3/2 pi w R* (N, a magnitude).
template <class L>
inline L jkr_pull_off_force(L r_eff, double w) {
  return 1.5 * std::numbers::pi * w * r_eff;
}

// The contact radius at overlap delta >= delta_b (the stable branch's a;
// below delta_b it is taken at delta_b). Closed form: with x = sqrt(a),
// x^4 - R* c x - R* delta = 0, c = sqrt(2 pi w / E*), a quartic whose
// resolvent cubic m^3 + R* delta m - (R* c)^2 / 8 = 0 has one real root for
// delta above the end of the stable branch (Cardano, in the form without
// cancellation); then x = (s + sqrt(2 R* c / s - s^2)) / 2, s = sqrt(2 m).
// For w -> 0 it tends to Hertz's sqrt(R* delta).
template <class L>
inline L jkr_contact_radius(double e_star, L r_eff, double w, L overlap) {
  const double c = std::sqrt(2.0 * std::numbers::pi * w / e_star);
  const L break_overlap = jkr_break_overlap(e_star, r_eff, w);
  const L delta = lanes::select(lanes::less(break_overlap, overlap), overlap, break_overlap);
  const L p3 = r_eff * delta / 3.0;               // P / 3
  const L half_q = r_eff * r_eff * c * c / 16.0;  // -Q / 2 > 0
  const L disc = half_q * half_q + p3 * p3 * p3;  // > 0 above the stable branch's end
  const L u = lanes::cbrt(half_q + lanes::sqrt(lanes::select(lanes::less(L{}, disc), disc, L{})));
  const L m = 2.0 * half_q / (u * u + p3 + p3 * p3 / (u * u));  // the cubic's real root
  const L s = lanes::sqrt(2.0 * m);
  const L inner = 2.0 * r_eff * c / s - s * s;
  const L x = 0.5 * (s + lanes::sqrt(lanes::select(lanes::less(L{}, inner), inner, L{})));
  // Without adhesion (w = 0: s = 0 and inner 0/0) Hertz's radius.
  return lanes::select(lanes::less(L{}, s), x * x,
                       lanes::sqrt(r_eff * lanes::select(lanes::less(L{}, overlap), overlap, L{})));
}

// The adhesive term of the force at contact radius a, sqrt(8 pi w E* a^3)
// (N, its magnitude: it pulls the spheres together).
template <class L>
inline L jkr_adhesive_force(double e_star, double w, L a) {
  const L a3 = a * a * a;
  return lanes::sqrt(8.0 * std::numbers::pi * w * e_star * a3);
}

// The elastic force at contact radius a (N; negative pulls the spheres
// together).
template <class L>
inline L jkr_elastic_force(double e_star, L r_eff, double w, L a) {
  const L a3 = a * a * a;
  return 4.0 * e_star * a3 / (3.0 * r_eff) - jkr_adhesive_force(e_star, w, a);
}

// The contact radius under a load P (N, positive pressing), JKR's closed
// form: a^3 = (3 R* / (4 E*)) (P + 3 pi w R* + sqrt(6 pi w R* P + (3 pi w R*)^2)),
// for P >= -pull-off force. For the checks.
inline double jkr_radius_under_load(double e_star, double r_eff, double w, double load) {
  const double f = 3.0 * std::numbers::pi * w * r_eff;
  return std::cbrt(3.0 * r_eff / (4.0 * e_star) * (load + f + std::sqrt(2.0 * f * load + f * f)));
}

// The contact's stiffness dF/d delta at zero load, 1.2 E* a0 with
// a0 = (9 pi w R*^2 / (2 E*))^(1/3): for the time step.
inline double jkr_stiffness_at_zero_load(double e_star, double r_eff, double w) {
  return 1.2 * e_star * std::cbrt(9.0 * std::numbers::pi * w * r_eff * r_eff / (2.0 * e_star));
}

// The work of adhesion, read by the adhesive normal parts (JKR, DMT).
inline constexpr MaterialKey kWorkOfAdhesionKey{
    "work_of_adhesion", "J/m^2", "JKR, DMT: work of adhesion w (twice the surface energy)",
    &Material::work_of_adhesion, Bound::kPositive};

// The part: JKR's adhesive contact in place of Hertz, with the same
// damping. Its history is the contact flag: a contact holds at a negative
// overlap down to the break overlap once it has formed.
struct Jkr {
  static constexpr std::string_view kName = "jkr";
  static constexpr std::string_view kSummary = "JKR adhesion, work of adhesion w";
  static constexpr bool kAdhesive = true;
  static constexpr bool kHoldsPastTouching = true;
  static constexpr std::array kKeys{kDampingKey, kWorkOfAdhesionKey};

  struct Constants {
    double modulus;  // E of the pair, Pa (eq. 5's; damping scales with E a)
    double gamma;    // damping time, s (0: forces.damping off)
    double e_star;   // E* = E / 2, Pa
    double w;        // work of adhesion, J/m^2
  };
  static Constants constants(const MaterialPair& m, const LawSwitches& on) {
    return {on.normal ? m.modulus : 0.0, on.damping ? m.damping : 0.0, jkr_modulus(m.modulus),
            m.work_of_adhesion};
  }
  // -delta_b: a held contact breaks this far beyond touching.
  static double reach(const Constants& c, double r_eff) {
    return -jkr_break_overlap(c.e_star, r_eff, c.w);
  }
  static double pull_off(const Constants& c, double r_eff) {
    return jkr_pull_off_force(r_eff, c.w);
  }
  // Hertz's collision time, and the period of the contact at zero load (a
  // settled or captured pair vibrates about it).
  static void time_scales(const Constants& c, const PairScale& p, TimeScales& out) {
    Hertz::time_scales({c.modulus, c.gamma}, p, out);
    const double k = jkr_stiffness_at_zero_load(c.e_star, p.r_eff, c.w);
    out.push_back(
        {"JKR contact period at zero load", 2.0 * std::numbers::pi * std::sqrt(p.m_eff / k), 50.0});
  }

  template <class L, class M>
  static M in_contact(const Constants& c, L overlap, L r_eff, M was_touching) {
    const M held =
        lanes::both(was_touching, lanes::less(jkr_break_overlap(c.e_star, r_eff, c.w), overlap));
    return lanes::either(touching(overlap), held);
  }
  // The elastic force at the contact radius a (laws/jkr.hpp) with the
  // same damping as Hertz's, gamma E a vn (E a is Hertz's stiffness at the
  // same contact radius), not clamped; its load is |F_elastic + 2
  // F_pull-off| (as LAMMPS' granular jkr) and its slip overlap a^2/R* (the
  // overlap Hertz would have at the contact radius a).
  template <class L, class M>
  static NormalTerms<L, M> terms(const Constants& c, M touching, L overlap, L r_eff, L vn) {
    const L a = lanes::select(touching, jkr_contact_radius(c.e_star, r_eff, c.w, overlap), L{});
    const L elastic = lanes::select(touching, jkr_elastic_force(c.e_star, r_eff, c.w, a), L{});
    const L load = lanes::abs(elastic + 2.0 * jkr_pull_off_force(r_eff, c.w));
    const L adhesion = lanes::select(touching, jkr_adhesive_force(c.e_star, c.w, a), L{});
    return {elastic - c.gamma * c.modulus * a * vn, lanes::select(touching, load, L{}),
            a * a / r_eff, M{}, adhesion};
  }
};

}  // namespace finepack::laws
