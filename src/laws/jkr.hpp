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

// What the law's arithmetic needs of a pair's E* and w, computed once per
// pair of materials (never per contact): w > 0.
struct JkrCoefficients {
  double e_star;         // E*, Pa
  double w;              // work of adhesion, J/m^2
  double c;              // sqrt(2 pi w / E*), of the overlap's equation
  double break_cube;     // 3 pi^2 w^2 / (64 E*^2): delta_b^3 = -break_cube R*
  double break_coef;     // its cube root: delta_b = -break_coef R*^(1/3)
  double half_q_coef;    // c^2 / 16
  double sqrt_adhesive;  // sqrt(8 pi w E*)
};
inline JkrCoefficients jkr_coefficients(double e_star, double w) {
  const double pi = std::numbers::pi;
  const double c = std::sqrt(2.0 * pi * w / e_star);
  const double break_cube = 3.0 * pi * pi * w * w / (64.0 * e_star * e_star);
  return {e_star,
          w,
          c,
          break_cube,
          lanes::cbrt(break_cube),
          c * c / 16.0,
          std::sqrt(8.0 * pi * w * e_star)};
}

// delta_b < 0: the overlap below which a JKR contact breaks,
// -(3 pi^2 w^2 R* / (64 E*^2))^(1/3).
template <class L>
inline L jkr_break_overlap(const JkrCoefficients& k, L r_eff) {
  return -k.break_coef * lanes::cbrt(r_eff);
}
inline double jkr_break_overlap(double e_star, double r_eff, double w) {
  return jkr_break_overlap(jkr_coefficients(e_star, w), r_eff);
}
// Whether overlap < 0 is above delta_b, without the cube root: -delta <
// -delta_b if and only if (-delta)^3 < break_cube R*.
template <class L>
inline auto jkr_above_break(const JkrCoefficients& k, L r_eff, L overlap) {
  const L gap = -overlap;
  return lanes::less(gap * gap * gap, k.break_cube * r_eff);
}

// The pull-off force, 3/2 pi w R* (N, a magnitude).
template <class L>
inline L jkr_pull_off_force(L r_eff, double w) {
  return 1.5 * std::numbers::pi * w * r_eff;
}

// The contact at overlap delta: x = sqrt(a), a the contact radius (m), and
// a^2/R* (m; = delta + c x, the overlap Hertz would have at the contact
// radius a), for delta above the end of the stable branch (a contact's
// delta is above delta_b, further up). Closed form: x^4 - R* c x - R* delta
// = 0, c = sqrt(2 pi w / E*), a quartic whose resolvent cubic m^3 + R*
// delta m - (R* c)^2 / 8 = 0 has one real root for delta above the stable
// branch's end (Cardano, in the form without cancellation, m = 2 h u^2 /
// (u^4 + p u^2 + p^2) with h = -Q/2 and p = P/3); then x = (s + sqrt(2 R* c
// / s - s^2)) / 2, s = sqrt(2 m). One division, three square roots and a
// cube root, each a vector operation (core/lanes.hpp); a^2/R* from the
// quartic itself rather than a division by R*.
template <class L>
struct JkrContact {
  L x, a, a2_over_r;
};
template <class L>
inline JkrContact<L> jkr_contact(const JkrCoefficients& k, L r_eff, L delta) {
  const L p3 = r_eff * delta * (1.0 / 3.0);        // P / 3
  const L half_q = r_eff * r_eff * k.half_q_coef;  // -Q / 2 > 0
  const L disc = half_q * half_q + p3 * p3 * p3;   // > 0 above the stable branch's end
  const L u = lanes::cbrt(half_q + lanes::sqrt(lanes::select(lanes::less(L{}, disc), disc, L{})));
  const L uu = u * u;
  // m = num / den; s = sqrt(2 m) = g / den and 1 / s = den / g with g =
  // sqrt(2 num den): one division for both.
  const L num = 2.0 * half_q * uu, den = uu * uu + p3 * uu + p3 * p3;
  const L g = lanes::sqrt(2.0 * num * den);
  const L inv = 1.0 / (g * den);
  const L s = g * g * inv;
  const L inner = 2.0 * k.c * r_eff * (den * den * inv) - s * s;
  const L x = 0.5 * (s + lanes::sqrt(lanes::select(lanes::less(L{}, inner), inner, L{})));
  return {x, x * x, delta + k.c * x};
}

// The contact radius at overlap delta >= delta_b (the stable branch's a;
// below delta_b it is taken at delta_b).
template <class L>
inline L jkr_contact_radius(const JkrCoefficients& k, L r_eff, L overlap) {
  const L break_overlap = jkr_break_overlap(k, r_eff);
  return jkr_contact(k, r_eff,
                     lanes::select(lanes::less(break_overlap, overlap), overlap, break_overlap))
      .a;
}
inline double jkr_contact_radius(double e_star, double r_eff, double w, double overlap) {
  return jkr_contact_radius(jkr_coefficients(e_star, w), r_eff, overlap);
}

// The adhesive term of the force at contact radius a = x^2, sqrt(8 pi w E*
// a^3) = sqrt(8 pi w E*) a x (N, its magnitude: it pulls the spheres
// together).
template <class L>
inline L jkr_adhesive_force(const JkrCoefficients& k, L a, L x) {
  return k.sqrt_adhesive * a * x;
}
inline double jkr_adhesive_force(double e_star, double w, double a) {
  return jkr_adhesive_force(jkr_coefficients(e_star, w), a, std::sqrt(a));
}

// The elastic force of the contact (N; negative pulls the spheres
// together): 4 E* a^3 / (3 R*) = (4/3) E* a (a^2/R*), less the adhesive term.
template <class L>
inline L jkr_elastic_force(const JkrCoefficients& k, const JkrContact<L>& at) {
  return (4.0 / 3.0) * k.e_star * at.a * at.a2_over_r - jkr_adhesive_force(k, at.a, at.x);
}
inline double jkr_elastic_force(double e_star, double r_eff, double w, double a) {
  const double x = std::sqrt(a);
  return jkr_elastic_force(jkr_coefficients(e_star, w), JkrContact<double>{x, a, a * a / r_eff});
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
    JkrCoefficients k;
  };
  static Constants constants(const MaterialPair& m, const LawSwitches& on) {
    return {on.normal ? m.modulus : 0.0, on.damping ? m.damping : 0.0,
            jkr_coefficients(jkr_modulus(m.modulus), m.work_of_adhesion)};
  }
  // -delta_b: a held contact breaks this far beyond touching.
  static double reach(const Constants& c, double r_eff) { return -jkr_break_overlap(c.k, r_eff); }
  static double pull_off(const Constants& c, double r_eff) {
    return jkr_pull_off_force(r_eff, c.k.w);
  }
  // Hertz's collision time, and the period of the contact at zero load (a
  // settled or captured pair vibrates about it).
  static void time_scales(const Constants& c, const PairScale& p, TimeScales& out) {
    Hertz::time_scales({c.modulus, c.gamma}, p, out);
    const double k = jkr_stiffness_at_zero_load(c.k.e_star, p.r_eff, c.k.w);
    out.push_back(
        {"JKR contact period at zero load", 2.0 * std::numbers::pi * std::sqrt(p.m_eff / k), 50.0});
  }

  template <class L, class M>
  static M in_contact(const Constants& c, L overlap, L r_eff, M was_contact) {
    const M held = lanes::both(was_contact, jkr_above_break(c.k, r_eff, overlap));
    return lanes::either(touching(overlap), held);
  }
  // The elastic force at the contact radius a (laws/jkr.hpp) with the
  // same damping as Hertz's, gamma E a vn (E a is Hertz's stiffness at the
  // same contact radius), not clamped; its load is |F_elastic + 2
  // F_pull-off| (as LAMMPS' granular jkr) and its slip overlap a^2/R* (the
  // overlap Hertz would have at the contact radius a).
  template <class L, class M>
  static NormalTerms<L, M> terms(const Constants& c, M contact, L overlap, L r_eff, L vn) {
    // In contact the overlap is above delta_b (in_contact): no clamp.
    const JkrContact<L> raw = jkr_contact(c.k, r_eff, overlap);
    const JkrContact<L> at{lanes::select(contact, raw.x, L{}), lanes::select(contact, raw.a, L{}),
                           lanes::select(contact, raw.a2_over_r, L{})};
    const L elastic = jkr_elastic_force(c.k, at);
    const L load = lanes::abs(elastic + 2.0 * jkr_pull_off_force(r_eff, c.k.w));
    return {elastic - c.gamma * c.modulus * at.a * vn, lanes::select(contact, load, L{}),
            at.a2_over_r, M{}, jkr_adhesive_force(c.k, at.a, at.x)};
  }
};

}  // namespace finepack::laws
