// Hamaker van der Waals attraction, docs/PHYSICS.md section 4 (paper eq. 10).
// The forces are attractive magnitudes (N, >= 0), applied along -n.
#pragma once

#include <cmath>

namespace finepack::laws {

// [choice] The gap the law sees: never below the minimum separation h_min.
inline double vdw_gap(double gap, double h_min) { return gap > h_min ? gap : h_min; }

// Whether a pair (or a sphere and the floor) at surface gap `gap` attracts:
// inside the cut-off h_cut beyond touching.
inline bool in_vdw_range(double gap, double cutoff) { return gap < cutoff; }

// Sphere-sphere, eq. 10, at a gap h > 0 (vdw_gap applied):
//   F = (H/6) 64 Ri^3 Rj^3 (h + Ri + Rj) / [(h^2 + 2(Ri + Rj) h)^2 (h^2 + 2(Ri + Rj) h + 4 Ri
//   Rj)^2]
inline double hamaker_sphere_sphere(double hamaker, double ri, double rj, double h) {
  const double touch = ri + rj;
  const double a = h * h + 2.0 * touch * h;
  const double b = a + 4.0 * ri * rj;
  const double rr = ri * rj;
  return hamaker / 6.0 * 64.0 * rr * rr * rr * (h + touch) / (a * a * b * b);
}

// Sphere-plane (R_j -> infinity): F = 2 H R^3 / (3 h^2 (h + 2R)^2).
inline double hamaker_sphere_plane(double hamaker, double r, double h) {
  const double s = h + 2.0 * r;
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

}  // namespace finepack::laws
