// Closed forms the suite compares the engine with. Written out here from the
// references, independently of src/laws, so that a slip in an engine law is
// not copied into its own yardstick.
#pragma once

namespace finepack::verify::theory {

// Reduced radius and mass of a collision (docs/PHYSICS.md section 1: the floor is a
// partner of infinite radius and mass).
struct Collision {
  double r_eff = 0.0;  // m
  double m_eff = 0.0;  // kg
};
double sphere_mass(double r, double density);
Collision sphere_sphere(double r1, double r2, double density);
Collision sphere_floor(double r, double density);

// Hertz impact (Johnson 1985, ch. 11; Chung & Ooi 2011, tests 1-2). The
// model's law Fn = (2/3) E sqrt(R) xi^1.5 (docs/PHYSICS.md eq. 5) is Hertz's
// (4/3) E* sqrt(R) xi^1.5 with E* = E/2 for two bodies of the same material.
//   xi_max = (15 m* v^2 / (16 E* sqrt(R)))^(2/5)
//   t_c    = 2 (xi_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) xi_max / v
double hertz_max_overlap(double modulus, const Collision& c, double v);
double hertz_duration(double modulus, const Collision& c, double v);

// Elastic energy of eq. 5 at overlap xi: int_0^xi (2/3) E sqrt(R) x^1.5 dx.
double hertz_energy(double modulus, double r_eff, double xi);

// Low-speed expansion of the restitution coefficient of the damped Hertz law
// (Ramirez, Poeschel, Brilliantov & Schwager, PRE 60, 4465, 1999; the same
// leading terms as the full series of Schwager & Poeschel, PRE 78, 051304,
// 2008):  e = 1 - C1 A alpha^(2/5) v^(1/5) + C2 A^2 alpha^(4/5) v^(2/5)
// with their A = (3/2) gamma and alpha = (2/3) E sqrt(R) / m* for eq. 5.
// C1 = (4/5)(5/4)^(3/5) B(3/5, 3/2) = 1.15344 (first-order energy loss on
// the elastic path, derived in docs/VERIFICATION.md), C2 = 0.79826 (quoted from
// Ramirez et al.; the suite checks it against the reference integration).
double restitution_series(double modulus, double gamma, const Collision& c, double v,
                          int terms = 2);
double restitution_c1();

// Hamaker (1937) interaction energies, W < 0, for a surface gap h > 0; their
// derivatives are docs/PHYSICS.md eq. 10 and the sphere-plane force of section 4.
double hamaker_energy_spheres(double hamaker, double r1, double r2, double h);
double hamaker_energy_plane(double hamaker, double r, double h);
// The attractive force magnitudes dW/dh (>= 0), differentiated from the energies above.
double hamaker_force_spheres(double hamaker, double r1, double r2, double h);
double hamaker_force_plane(double hamaker, double r, double h);
// The sphere-plane force in the form of docs/PHYSICS.md eq. 10b,
// 2 H R^3 / (3 h^2 (h + 2R)^2), at the gap clipped at h_min; none at or
// beyond the cut-off.
double hamaker_pull_plane(double hamaker, double h_min, double cutoff, double r, double gap);

}  // namespace finepack::verify::theory
