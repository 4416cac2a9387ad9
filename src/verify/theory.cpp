#include "verify/theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace finepack::verify::theory {
namespace {

double beta(double a, double b) { return std::tgamma(a) * std::tgamma(b) / std::tgamma(a + b); }

}  // namespace

double sphere_mass(double r, double density) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
}

Collision sphere_sphere(double r1, double r2, double density) {
  const double m1 = sphere_mass(r1, density), m2 = sphere_mass(r2, density);
  return {r1 * r2 / (r1 + r2), m1 * m2 / (m1 + m2)};
}

Collision sphere_floor(double r, double density) { return {r, sphere_mass(r, density)}; }

double hertz_max_overlap(double modulus, const Collision& c, double v) {
  const double e_star = 0.5 * modulus;
  return std::pow(15.0 * c.m_eff * v * v / (16.0 * e_star * std::sqrt(c.r_eff)), 0.4);
}

double hertz_duration(double modulus, const Collision& c, double v) {
  // With u = x^(5/2): int_0^1 (1 - x^(5/2))^(-1/2) dx = (2/5) B(2/5, 1/2).
  return 2.0 * (0.4 * beta(0.4, 0.5)) * hertz_max_overlap(modulus, c, v) / v;
}

double hertz_energy(double modulus, double r_eff, double xi) {
  return (4.0 / 15.0) * modulus * std::sqrt(r_eff) * std::pow(xi, 2.5);
}

double restitution_c1() {
  // First-order loss: dE = int gamma E sqrt(R xi) xi'^2 dt along the elastic
  // path = 2 gamma E sqrt(R) v xi_max^(3/2) (2/5) B(3/5, 3/2); 1 - e = dE/(m* v^2).
  return 0.8 * std::pow(1.25, 0.6) * beta(0.6, 1.5);
}

double restitution_series(double modulus, double gamma, const Collision& c, double v, int terms) {
  constexpr double kC2 = 0.79826;  // Ramirez et al. 1999
  const double a = 1.5 * gamma;
  const double alpha = (2.0 / 3.0) * modulus * std::sqrt(c.r_eff) / c.m_eff;
  const double x = a * std::pow(alpha, 0.4) * std::pow(v, 0.2);
  double e = 1.0 - restitution_c1() * x;
  if (terms >= 2) e += kC2 * x * x;
  return e;
}

double hamaker_energy_spheres(double hamaker, double r1, double r2, double h) {
  // W = -(H/6) [2 R1 R2 / (c^2 - (R1+R2)^2) + 2 R1 R2 / (c^2 - (R1-R2)^2)
  //             + ln((c^2 - (R1+R2)^2) / (c^2 - (R1-R2)^2))],  c = h + R1 + R2,
  // with the differences of squares factored so that small gaps lose nothing.
  const double outer = h * (h + 2.0 * (r1 + r2));        // c^2 - (R1+R2)^2
  const double inner = (h + 2.0 * r1) * (h + 2.0 * r2);  // c^2 - (R1-R2)^2
  return -(hamaker / 6.0) *
         (2.0 * r1 * r2 / outer + 2.0 * r1 * r2 / inner + std::log(outer / inner));
}

double hamaker_energy_plane(double hamaker, double r, double h) {
  return -(hamaker / 6.0) * (r / h + r / (h + 2.0 * r) + std::log(h / (h + 2.0 * r)));
}

double hamaker_force_spheres(double hamaker, double r1, double r2, double h) {
  // -dW/dh term by term: d/dh [2 R1R2/outer] = -2 R1R2 outer'/outer^2, etc.
  const double outer = h * (h + 2.0 * (r1 + r2));
  const double d_outer = 2.0 * h + 2.0 * (r1 + r2);
  const double inner = (h + 2.0 * r1) * (h + 2.0 * r2);
  const double d_inner = 2.0 * h + 2.0 * (r1 + r2);
  const double k = 2.0 * r1 * r2;
  const double dw =
      -(hamaker / 6.0) * (-k * d_outer / (outer * outer) - k * d_inner / (inner * inner) +
                          d_outer / outer - d_inner / inner);
  return dw;  // W grows (towards 0) with h, so the attraction is +dW/dh
}

double hamaker_force_plane(double hamaker, double r, double h) {
  const double s = h + 2.0 * r;
  const double dw = -(hamaker / 6.0) * (-r / (h * h) - r / (s * s) + 1.0 / h - 1.0 / s);
  return dw;
}

double hamaker_pull_plane(double hamaker, double h_min, double cutoff, double r, double gap) {
  if (!(gap < cutoff)) return 0.0;
  const double h = std::max(gap, h_min);
  return 2.0 * hamaker * r * r * r / (3.0 * h * h * (h + 2.0 * r) * (h + 2.0 * r));
}

}  // namespace finepack::verify::theory
