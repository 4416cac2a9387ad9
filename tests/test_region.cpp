// Measures in a region: a sphere's volume inside a box or a cylinder against
// closed forms (half, quarter, a cut cap, a sphere through a cylinder), its
// periodic images, a lattice's porosity, and the keys' faults.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "analysis/coordination.hpp"
#include "analysis/region.hpp"
#include "config/config_error.hpp"
#include "config/load_case.hpp"

namespace finepack {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 25e-6;
const double kSphere = 4.0 / 3.0 * kPi * kR * kR * kR;

Region box(const Vec3& lo, const Vec3& hi) {
  Region g;
  g.lo = lo, g.hi = hi;
  return g;
}

TEST(Region, ASphereOnAFaceAnEdgeOrACornerOfABox) {
  const Region g = box({0, 0, 0}, {1e-3, 1e-3, 1e-3});
  EXPECT_NEAR(sphere_volume_in(g, {0.0, 5e-4, 5e-4}, kR, 0, 0), kSphere / 2, 1e-12 * kSphere);
  EXPECT_NEAR(sphere_volume_in(g, {0.0, 0.0, 5e-4}, kR, 0, 0), kSphere / 4, 1e-12 * kSphere);
  EXPECT_NEAR(sphere_volume_in(g, {0.0, 0.0, 0.0}, kR, 0, 0), kSphere / 8, 1e-12 * kSphere);
  EXPECT_NEAR(sphere_volume_in(g, {5e-4, 5e-4, 5e-4}, kR, 0, 0), kSphere, 1e-14 * kSphere);
  EXPECT_EQ(sphere_volume_in(g, {-kR, 5e-4, 5e-4}, kR, 0, 0), 0.0);
}

TEST(Region, ASphereCutByASideLosesItsCap) {
  // The centre R/2 inside the side x = 0: the cap of height R/2 beyond it
  // is out, pi h^2 (3R - h) / 3; the slices' cut begins at radius R/2 (a
  // kink in the integrand, where the integral is split): to 1e-9 of the
  // sphere.
  const Region g = box({0, 0, 0}, {1e-3, 1e-3, 1e-3});
  const double h = 0.5 * kR, cap = kPi * h * h * (3 * kR - h) / 3;
  EXPECT_NEAR(sphere_volume_in(g, {0.5 * kR, 5e-4, 5e-4}, kR, 0, 0), kSphere - cap, 1e-9 * kSphere);
  // Also cut by the top: the cap above z = 1 mm (its centre R/3 below)
  // is out too, but for the part the two caps share.
  const double h2 = 2.0 * kR / 3, cap2 = kPi * h2 * h2 * (3 * kR - h2) / 3;
  const double both = sphere_volume_in(g, {0.5 * kR, 5e-4, 1e-3 - kR / 3}, kR, 0, 0);
  EXPECT_LT(both, kSphere - cap2);
  EXPECT_GT(both, kSphere - cap - cap2);
}

TEST(Region, ASpherePiercedByACylinder) {
  // The part of a sphere within a cylinder of radius a through its
  // centre: 4 pi / 3 (R^3 - (R^2 - a^2)^(3/2)).
  for (const double a : {0.3 * kR, 0.5 * kR, 0.9 * kR}) {
    Region g;
    g.kind = Region::Kind::kCylinder;
    g.cx = 4e-4, g.cy = 3e-4, g.radius = a;
    g.lo.z = 0.0, g.hi.z = 1e-3;
    const double expected = 4.0 * kPi / 3.0 * (std::pow(kR, 3) - std::pow(kR * kR - a * a, 1.5));
    EXPECT_NEAR(sphere_volume_in(g, {4e-4, 3e-4, 5e-4}, kR, 0, 0), expected, 1e-9 * kSphere) << a;
  }
}

TEST(Region, ASphereAcrossThePeriodicBoundaryCountsWhole) {
  const double L = 4e-4;
  const Region g = box({0, 0, 0}, {L, L, 1e-3});
  EXPECT_NEAR(sphere_volume_in(g, {0.1 * kR, 0.3 * kR, 5e-4}, kR, L, L), kSphere, 1e-6 * kSphere);
  // Without the images only the part in the box's corner counts.
  EXPECT_LT(sphere_volume_in(g, {0.1 * kR, 0.3 * kR, 5e-4}, kR, 0, 0), 0.5 * kSphere);
}

TEST(Region, ASimpleCubicLatticeHasItsPorosityInAnyAlignedBox) {
  // Spheres of radius R at 2R spacing, a box from centre to centre: 1 - pi/6.
  Particles p;
  const int n = 6;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add(kR, 2500.0, {(2 * i + 1) * kR, (2 * j + 1) * kR, (2 * k + 1) * kR});
  Domain d;
  d.lx = d.ly = 2 * n * kR;
  const Region g = box({kR, 3 * kR, 3 * kR}, {7 * kR, 9 * kR, 9 * kR});
  const RegionMeasures m = measure_region(p, d, g, coordination_numbers(p, d));
  EXPECT_NEAR(m.porosity, 1.0 - kPi / 6.0, 1e-9);
  EXPECT_EQ(m.centres, 4u * 4u * 4u);  // the faces' centres count as inside
  EXPECT_DOUBLE_EQ(m.d50, 2 * kR);
}

TEST(Region, TheKeysFaultsAreNamed) {
  const auto error = [](const std::string& text) {
    try {
      (void)load_case_text(text, "case.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("output.region_box = [0, 0, 0, 1e-3, 1e-3]\n").find("expected 6 numbers"),
            std::string::npos);
  EXPECT_NE(error("output.region_box = [0, 0, 1e-3, 1e-3, 1e-3, 0]\n").find("z1 > z0"),
            std::string::npos);
  EXPECT_NE(error("output.region_cylinder = [0, 0, 0, 0, 1e-3]\n").find("radius > 0"),
            std::string::npos);
  EXPECT_NE(error("output.region_box = [0, 0, 0, 1, 1, 1]\n"
                  "output.region_cylinder = [0, 0, 1, 0, 1]\n")
                .find("one region at a time"),
            std::string::npos);
}

}  // namespace
}  // namespace finepack
