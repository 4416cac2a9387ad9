// The exact sphere-in-slab volume behind the bulk porosity (docs/PHYSICS.md
// section 8), against closed forms and an independent numerical integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/sphere_slab.hpp"

namespace finepack {
namespace {

// Integrates, over the sphere's footprint disc, the length of the vertical
// chord [zc - h, zc + h] (h = sqrt(R^2 - x^2 - y^2)) that lies in the slab:
// a 2-D midpoint rule in polar coordinates, independent of the slicing
// formula under test. The integrand is smooth in the radial coordinate
// except at the rim and at the slab's cut circles, where it has only kinks
// or square-root edges, so n = 4000 radial points give about 1e-6 relative.
double numeric_slab_volume(double radius, double zc, double z_lo, double z_hi) {
  const int n = 4000;
  const double dr = radius / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) * dr;  // distance from the axis
    const double h = std::sqrt(radius * radius - s * s);
    const double chord = std::fmax(0.0, std::fmin(zc + h, z_hi) - std::fmax(zc - h, z_lo));
    sum += chord * 2.0 * std::numbers::pi * s * dr;  // ring area times chord (axisymmetric)
  }
  return sum;
}

TEST(AnalysisSphereSlab, ClosedForms) {
  const double r = 30e-6;
  const double zc = 1e-4;
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(sphere_slab_volume(r, zc, zc - 2 * r, zc + 2 * r), sphere, 1e-14 * sphere);
  EXPECT_NEAR(sphere_slab_volume(r, zc, zc, zc + 5 * r), 0.5 * sphere, 1e-14 * sphere);
  EXPECT_EQ(sphere_slab_volume(r, zc, zc + r, zc + 2 * r), 0.0);          // touches only
  EXPECT_EQ(sphere_slab_volume(r, zc, zc + 0.5 * r, zc - 0.5 * r), 0.0);  // empty slab
  // Cap of height h: pi h^2 (3R - h) / 3.
  for (const double h : {0.1 * r, 0.5 * r, 1.3 * r}) {
    const double cap = std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
    EXPECT_NEAR(sphere_slab_volume(r, zc, zc + r - h, zc + 10 * r), cap, 1e-13 * sphere);
    EXPECT_NEAR(sphere_slab_volume(r, zc, zc - 10 * r, zc - r + h), cap, 1e-13 * sphere);
  }
}

TEST(AnalysisSphereSlab, MatchesNumericalIntegration) {
  const double r = 25e-6;
  const double zc = 7e-5;
  const double sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double cuts[][2] = {{-0.9, -0.2}, {-0.3, 0.6}, {0.4, 2.0}, {-2.0, -0.95}, {-0.05, 0.05}};
  for (const auto& c : cuts) {
    const double lo = zc + c[0] * r;
    const double hi = zc + c[1] * r;
    EXPECT_NEAR(sphere_slab_volume(r, zc, lo, hi), numeric_slab_volume(r, zc, lo, hi),
                1e-5 * sphere)
        << "slab [" << c[0] << ", " << c[1] << "] R";
  }
}

}  // namespace
}  // namespace finepack
