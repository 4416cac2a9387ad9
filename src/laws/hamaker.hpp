// Hamaker van der Waals attraction, docs/PHYSICS.md section 4 (paper eq. 10).
// The forces are attractive magnitudes (N, >= 0), applied along -n.
#pragma once

#include <cmath>
#include <numbers>

#include "core/lanes.hpp"
#include "laws/part.hpp"
#include "laws/switches.hpp"

namespace finepack::laws {

// [choice] The gap the law sees: never below the minimum separation h_min.
template <class L>
inline L vdw_gap(L gap, double h_min) {
  return lanes::select(lanes::less(lanes::broadcast(h_min, gap), gap), gap,
                       lanes::broadcast(h_min, gap));
}

// Whether a pair (or a sphere and a wall) at surface gap `gap` attracts:
// inside the cut-off h_cut beyond touching.
template <class L>
inline auto in_vdw_range(L gap, double cutoff) {
  return lanes::less(gap, lanes::broadcast(cutoff, gap));
}

// Sphere-sphere, eq. 10, at a gap h > 0 (vdw_gap applied):
//   F = (H/6) 64 Ri^3 Rj^3 (h + Ri + Rj) / [(h^2 + 2(Ri + Rj) h)^2 (h^2 + 2(Ri + Rj) h + 4 Ri
//   Rj)^2]
template <class L>
inline L hamaker_sphere_sphere(double hamaker, L ri, L rj, L h) {
  const L touch = ri + rj;
  const L a = h * h + 2.0 * touch * h;
  const L b = a + 4.0 * ri * rj;
  const L rr = ri * rj;
  return hamaker / 6.0 * 64.0 * rr * rr * rr * (h + touch) / (a * a * b * b);
}

// Sphere-plane (R_j -> infinity): F = 2 H R^3 / (3 h^2 (h + 2R)^2).
template <class L>
inline L hamaker_sphere_plane(double hamaker, L r, L h) {
  const L s = h + 2.0 * r;
  return 2.0 * hamaker * r * r * r / (3.0 * h * h * s * s);
}

// Near contact (h << R*, the Derjaguin limit), for estimates: the force
// H R* / (6 h^2), the depth of the well H R* / (6 h) and the stiffness
// |dF/dh| = H R* / (3 h^3), with R* the effective radius (R for the floor).
inline double hamaker_force_near_contact(double hamaker, double r_eff, double h) {
  return hamaker * r_eff / (6.0 * h * h);
}
inline double hamaker_well_near_contact(double hamaker, double r_eff, double h) {
  return hamaker * r_eff / (6.0 * h);
}
inline double hamaker_stiffness_near_contact(double hamaker, double r_eff, double h) {
  return hamaker * r_eff / (3.0 * std::pow(h, 3));
}

// Interaction energy of two spheres (Hamaker 1937), W(h) < 0; its derivative
// gives hamaker_sphere_sphere, which the tests check by finite differences.
double hamaker_energy_sphere_sphere(double hamaker, double ri, double rj, double h);

// Energy of a sphere and a half-space: -(H/6) [R/h + R/(h+2R) + ln(h/(h+2R))].
double hamaker_energy_sphere_plane(double hamaker, double r, double h);

// What a cohesion part gives a pair: the attraction's magnitude along -n
// (N, >= 0) and whether the pair is inside its range.
template <class L, class M = decltype(lanes::less(L{}, L{}))>
struct Attraction {
  L force;
  M in_range;
};

// The part: Hamaker's van der Waals attraction, acting at a distance up to
// the cut-off h_cut (a run's value: given, or resolved from the sizes).
struct Hamaker {
  static constexpr std::string_view kName = "hamaker";
  static constexpr std::string_view kSummary = "Hamaker van der Waals attraction (eq. 10)";
  static constexpr bool kActsAtDistance = true;
  static constexpr std::array<MaterialKey, 2> kKeys{
      {{"hamaker", "J", "Hamaker constant H_a (eq. 10)", &Material::hamaker, Bound::kNonNegative},
       {"min_separation", "m", "minimum separation h_min of the vdW force",
        &Material::min_separation, Bound::kPositive}}};

  struct Constants {
    double hamaker;  // H, J
    double h_min;    // m
    double cutoff;   // m, h_cut: the gap beyond which no pair attracts
  };
  static Constants constants(const MaterialPair& m, double cutoff) {
    return {m.hamaker, m.min_separation, cutoff};
  }
  static double reach(const Constants& c) { return c.cutoff; }
  // N, the attraction at contact (h = h_min), near contact: H R* / (6 h_min^2).
  static double contact_force(const Constants& c, double r_eff) {
    return hamaker_force_near_contact(c.hamaker, r_eff, c.h_min);
  }
  // m/s, the speed a pair at rest gains falling from the cut-off to h_min:
  // sqrt(2 W / m*), W the well's depth H R* / (6 h_min).
  static double capture_speed(const Constants& c, const PairScale& p) {
    return std::sqrt(2.0 * hamaker_well_near_contact(c.hamaker, p.r_eff, c.h_min) / p.m_eff);
  }
  // The oscillation period in the well near h_min, of stiffness H R* / (3 h_min^3):
  // it matters only while a gap closes through h_min, a transient, so 20
  // steps per period keep it accurate (Verlet is stable to period / pi).
  static void time_scales(const Constants& c, const PairScale& p, TimeScales& out) {
    if (!(c.hamaker > 0.0)) return;
    const double k = hamaker_stiffness_near_contact(c.hamaker, p.r_eff, c.h_min);
    out.push_back({"vdW period", 2.0 * std::numbers::pi * std::sqrt(p.m_eff / k), 20.0});
  }

  // A sphere pair at surface gap `gap` (R_i + R_j - r negated).
  template <class L>
  static Attraction<L> pair(const Constants& c, L ri, L rj, L gap) {
    const auto in_range = in_vdw_range(gap, c.cutoff);
    return {lanes::select(in_range, hamaker_sphere_sphere(c.hamaker, ri, rj, vdw_gap(gap, c.h_min)),
                          L{}),
            in_range};
  }
  // A sphere and a wall (a partner of infinite radius).
  template <class L>
  static Attraction<L> wall(const Constants& c, L r, L gap) {
    const auto in_range = in_vdw_range(gap, c.cutoff);
    return {lanes::select(in_range, hamaker_sphere_plane(c.hamaker, r, vdw_gap(gap, c.h_min)), L{}),
            in_range};
  }
};

// The part that attracts nothing (forces.vdw = false).
struct NoCohesion {
  static constexpr std::string_view kName = "none";
  static constexpr std::string_view kSummary = "no attraction at a distance";
  static constexpr bool kActsAtDistance = false;
  static constexpr std::array<MaterialKey, 0> kKeys{};
  struct Constants {};
  static Constants constants(const MaterialPair& /*m*/, double /*cutoff*/) { return {}; }
  static double reach(const Constants& /*c*/) { return 0.0; }
  static double contact_force(const Constants& /*c*/, double /*r_eff*/) { return 0.0; }
  static double capture_speed(const Constants& /*c*/, const PairScale& /*p*/) { return 0.0; }
  static void time_scales(const Constants& /*c*/, const PairScale& /*p*/, TimeScales& /*out*/) {}
  template <class L>
  static Attraction<L> pair(const Constants& /*c*/, L /*ri*/, L /*rj*/, L /*gap*/) {
    return {L{}, decltype(lanes::less(L{}, L{})){}};
  }
  template <class L>
  static Attraction<L> wall(const Constants& /*c*/, L /*r*/, L /*gap*/) {
    return {L{}, decltype(lanes::less(L{}, L{})){}};
  }
};

}  // namespace finepack::laws
