// The paper's lattice insertion (docs/PHYSICS.md section 7): site count, box, no
// overlaps even at the largest jitter, seeded reproducibility.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "insertion/lattice.hpp"
#include "insertion/size_distribution.hpp"

namespace finepack {
namespace {

constexpr double kUm = 1e-6;
constexpr double kDensity = 2500.0;

// O(N^2) reference: the smallest gap R_ij - R_i - R_j over all pairs,
// minimum image in x and y (independent of the library's cell search).
double smallest_gap(const Particles& p, const Domain& dom) {
  double gap = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 d = dom.minimum_image(p.position[j] - p.position[i]);
      gap = std::min(gap, norm(d) - p.radius[i] - p.radius[j]);
    }
  }
  return gap;
}

std::vector<double> bimodal_4500() {
  return sample_diameters(Bimodal{50 * kUm, 100 * kUm, 8, 2}, 4500, 1);
}

TEST(InsertionLattice, PaperLatticeHasCountBoxAndSiteOrder) {
  const LatticeSpec spec;  // 15 x 15 x 20, factor 1.1
  const InsertionResult r = insert_lattice(spec, bimodal_4500(), kDensity);
  const double a = 1.1 * 100 * kUm;
  ASSERT_EQ(r.particles.size(), 4500u);
  EXPECT_DOUBLE_EQ(r.cell_length, a);
  EXPECT_DOUBLE_EQ(r.domain.lx, 15 * a);
  EXPECT_DOUBLE_EQ(r.domain.ly, 15 * a);
  EXPECT_TRUE(r.domain.floor);
  // x fastest, then y, then z; no position jitter by default.
  const auto& x = r.particles.position;
  EXPECT_EQ(x[0], (Vec3{0.5 * a, 0.5 * a, 0.5 * a}));
  EXPECT_EQ(x[1], (Vec3{1.5 * a, 0.5 * a, 0.5 * a}));
  EXPECT_EQ(x[15], (Vec3{0.5 * a, 1.5 * a, 0.5 * a}));
  EXPECT_EQ(x[225], (Vec3{0.5 * a, 0.5 * a, 1.5 * a}));
  EXPECT_EQ(x[4499], (Vec3{14.5 * a, 14.5 * a, 19.5 * a}));
  // Mass from the density (docs/PHYSICS.md section 1).
  const double rr = r.particles.radius[0];
  EXPECT_DOUBLE_EQ(r.particles.mass[0], 4.0 / 3.0 * std::numbers::pi * rr * rr * rr * kDensity);
}

TEST(InsertionLattice, SizesAreAShuffleOfTheList) {
  const std::vector<double> d = bimodal_4500();
  const InsertionResult r = insert_lattice(LatticeSpec{}, d, kDensity);
  std::vector<double> got;
  for (double radius : r.particles.radius) got.push_back(2 * radius);
  std::vector<double> sorted = got;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, d);  // same multiset: exact counts survive
  // Sites are assigned at random: the 3600 small spheres, listed first, are
  // spread over the box; the bottom half holds about half of them.
  const long small_low =
      std::count_if(got.begin(), got.begin() + 2250, [](double x) { return x < 75 * kUm; });
  EXPECT_NEAR(small_low, 1800, 100);
}

TEST(InsertionLattice, NothingOverlapsEvenAtFullPositionJitter) {
  LatticeSpec spec;
  spec.position_jitter = 1.0;
  spec.velocity_jitter = 0.05;
  spec.z_offset = 3 * kUm;
  const InsertionResult r = insert_lattice(spec, bimodal_4500(), kDensity);
  EXPECT_GT(smallest_gap(r.particles, r.domain), 0.0);
  const double a = r.cell_length;
  for (std::size_t s = 0; s < r.particles.size(); ++s) {
    const Vec3& x = r.particles.position[s];
    const double rad = r.particles.radius[s];
    const Vec3 cell_centre = {(s % 15 + 0.5) * a, (s / 15 % 15 + 0.5) * a,
                              (s / 225 + 0.5) * a + spec.z_offset};
    ASSERT_LE(std::abs(x.x - cell_centre.x), 0.5 * a - rad);  // inside its own cell
    ASSERT_LE(std::abs(x.y - cell_centre.y), 0.5 * a - rad);
    ASSERT_LE(std::abs(x.z - cell_centre.z), 0.5 * a - rad);
    ASSERT_GE(x.z - rad, spec.z_offset);
    for (double v :
         {r.particles.velocity[s].x, r.particles.velocity[s].y, r.particles.velocity[s].z}) {
      ASSERT_LE(std::abs(v), spec.velocity_jitter);
    }
  }
  // The jitter is actually applied.
  EXPECT_NE(r.particles.position[0].x, 0.5 * a);
}

TEST(InsertionLattice, SameSeedSameStateOtherSeedOtherState) {
  LatticeSpec spec;
  spec.nx = spec.ny = 6;
  spec.nz = 5;
  spec.position_jitter = 0.5;
  const std::vector<double> d =
      sample_diameters(Gaussian{55 * kUm, 2 * kUm, 50 * kUm, 60 * kUm}, 180, 7);
  const InsertionResult a = insert_lattice(spec, d, kDensity);
  const InsertionResult b = insert_lattice(spec, d, kDensity);
  EXPECT_EQ(a.particles.radius, b.particles.radius);
  EXPECT_TRUE(std::equal(a.particles.position.begin(), a.particles.position.end(),
                         b.particles.position.begin()));
  EXPECT_TRUE(std::equal(a.particles.velocity.begin(), a.particles.velocity.end(),
                         b.particles.velocity.begin()));
  spec.seed += 1;
  const InsertionResult c = insert_lattice(spec, d, kDensity);
  EXPECT_NE(a.particles.radius, c.particles.radius);
  EXPECT_FALSE(std::equal(a.particles.velocity.begin(), a.particles.velocity.end(),
                          c.particles.velocity.begin()));
  EXPECT_FALSE(std::equal(a.particles.position.begin(), a.particles.position.end(),
                          c.particles.position.begin()));
}

TEST(InsertionLattice, ZeroJitterGivesAPerfectRestingLattice) {
  LatticeSpec spec;
  spec.nx = spec.ny = spec.nz = 2;
  spec.velocity_jitter = 0.0;
  const InsertionResult r = insert_lattice(spec, std::vector<double>(8, 50 * kUm), kDensity);
  for (const Vec3& v : r.particles.velocity) EXPECT_EQ(v, (Vec3{}));
}

TEST(InsertionLattice, RefusesBadInput) {
  const auto message = [](const LatticeSpec& s, std::size_t n) {
    try {
      insert_lattice(s, std::vector<double>(n, 50 * kUm), kDensity);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const LatticeSpec ok;
  EXPECT_NE(message(ok, 4499).find("15 x 15 x 20 = 4500 sites but 4499 diameters"),
            std::string::npos);
  LatticeSpec s = ok;
  s.cell_factor = 1.0;
  EXPECT_NE(message(s, 4500).find("cell_factor must be above 1"), std::string::npos);
  s = ok;
  s.nz = 0;
  EXPECT_NE(message(s, 0).find("nx, ny, nz must be positive"), std::string::npos);
  s = ok;
  s.velocity_jitter = -0.1;
  EXPECT_NE(message(s, 4500).find("velocity_jitter"), std::string::npos);
  s = ok;
  s.position_jitter = 1.5;
  EXPECT_NE(message(s, 4500).find("position_jitter"), std::string::npos);
  s = ok;
  s.z_offset = -1e-6;
  EXPECT_NE(message(s, 4500).find("z_offset"), std::string::npos);
  EXPECT_THROW(insert_lattice(LatticeSpec{}, std::vector<double>(4500, 50 * kUm), 0.0),
               std::invalid_argument);
  std::vector<double> bad(4500, 50 * kUm);
  bad[17] = -1.0;
  EXPECT_THROW(insert_lattice(LatticeSpec{}, bad, kDensity), std::invalid_argument);
}

}  // namespace
}  // namespace finepack
