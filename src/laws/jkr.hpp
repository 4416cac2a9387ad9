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

namespace finepack::laws {

// E* of two equal materials, from the modulus E = Y/(1-sigma^2) of eq. 5.
inline double jkr_modulus(double modulus) { return 0.5 * modulus; }

// delta_b < 0: the overlap below which a JKR contact breaks.
inline double jkr_break_overlap(double e_star, double r_eff, double w) {
  const double pi = std::numbers::pi;
  return -std::cbrt(3.0 * pi * pi * w * w * r_eff / (64.0 * e_star * e_star));
}

// The pull-off force, 3/2 pi w R* (N, a magnitude).
inline double jkr_pull_off_force(double r_eff, double w) {
  return 1.5 * std::numbers::pi * w * r_eff;
}

// The contact radius at overlap delta >= delta_b (the stable branch's a;
// below delta_b it is taken at delta_b). Closed form: with x = sqrt(a),
// x^4 - R* c x - R* delta = 0, c = sqrt(2 pi w / E*), a quartic whose
// resolvent cubic m^3 + R* delta m - (R* c)^2 / 8 = 0 has one real root for
// delta above the end of the stable branch (Cardano, in the form without
// cancellation); then x = (s + sqrt(2 R* c / s - s^2)) / 2, s = sqrt(2 m).
// For w -> 0 it tends to Hertz's sqrt(R* delta).
inline double jkr_contact_radius(double e_star, double r_eff, double w, double overlap) {
  const double c = std::sqrt(2.0 * std::numbers::pi * w / e_star);
  const double delta =
      overlap > jkr_break_overlap(e_star, r_eff, w) ? overlap : jkr_break_overlap(e_star, r_eff, w);
  const double p3 = r_eff * delta / 3.0;               // P / 3
  const double half_q = r_eff * r_eff * c * c / 16.0;  // -Q / 2 > 0
  const double disc = half_q * half_q + p3 * p3 * p3;  // > 0 above the stable branch's end
  const double u = std::cbrt(half_q + std::sqrt(disc > 0.0 ? disc : 0.0));
  const double m = 2.0 * half_q / (u * u + p3 + p3 * p3 / (u * u));  // the cubic's real root
  const double s = std::sqrt(2.0 * m);
  const double inner = 2.0 * r_eff * c / s - s * s;
  const double x = 0.5 * (s + std::sqrt(inner > 0.0 ? inner : 0.0));
  // Without adhesion (w = 0: s = 0 and inner 0/0) Hertz's radius.
  return s > 0.0 ? x * x : std::sqrt(r_eff * (overlap > 0.0 ? overlap : 0.0));
}

// The adhesive term of the force at contact radius a, sqrt(8 pi w E* a^3)
// (N, its magnitude: it pulls the spheres together).
inline double jkr_adhesive_force(double e_star, double w, double a) {
  const double a3 = a * a * a;
  return std::sqrt(8.0 * std::numbers::pi * w * e_star * a3);
}

// The elastic force at contact radius a (N; negative pulls the spheres
// together).
inline double jkr_elastic_force(double e_star, double r_eff, double w, double a) {
  const double a3 = a * a * a;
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

}  // namespace finepack::laws
