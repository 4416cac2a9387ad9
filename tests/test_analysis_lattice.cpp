// Coordination, porosity and RDF on crystals whose answers are known in
// closed form (docs/PHYSICS.md section 8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "analysis/coordination.hpp"
#include "analysis/porosity.hpp"
#include "analysis/rdf.hpp"
#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {
namespace {

constexpr double kD = 50e-6;  // m, diameter
constexpr double kR = 0.5 * kD;
constexpr double kDensity = 2500.0;  // kg/m^3

struct Packing {
  Particles particles;
  Domain domain;
  std::vector<int> layer;  // layer index of each slot, 0 = bottom
};

// Simple cubic lattice of touching spheres: n x n sites in the periodic plane,
// `layers` layers, bottom layer resting on the floor (z = R).
Packing simple_cubic(int n, int layers) {
  Packing p;
  p.domain.lx = p.domain.ly = n * kD;
  for (int k = 0; k < layers; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        p.particles.add(kR, kDensity, {(i + 0.5) * kD, (j + 0.5) * kD, kR + k * kD});
        p.layer.push_back(k);
      }
    }
  }
  return p;
}

// FCC crystal of touching spheres, cubic cell a = sqrt(2) d with the [001]
// axis along z: n x n cells in the plane, 2 * cells_z layers a/2 apart, each
// holding 2 n^2 spheres; bottom layer at z = R.
Packing fcc(int n, int cells_z) {
  Packing p;
  const double a = std::numbers::sqrt2 * kD;
  p.domain.lx = p.domain.ly = n * a;
  for (int k = 0; k < 2 * cells_z; ++k) {
    const double shift = (k % 2) * 0.5 * a;  // odd layers fill the face centres
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double z = kR + k * 0.5 * a;
        p.particles.add(kR, kDensity, {i * a + shift, j * a, z});
        p.particles.add(kR, kDensity, {i * a + shift + 0.5 * a, j * a + 0.5 * a, z});
        p.layer.push_back(k);
        p.layer.push_back(k);
      }
    }
  }
  // Wrap the shifted sites into the box, so the test also runs on wrapped input.
  for (Vec3& x : p.particles.position) p.domain.wrap(x);
  return p;
}

TEST(AnalysisCoordination, SimpleCubicInteriorHasSix) {
  const int n = 5;
  const int layers = 6;
  const Packing p = simple_cubic(n, layers);
  const std::vector<int> z = coordination_numbers(p.particles, p.domain);
  ASSERT_EQ(z.size(), p.particles.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const bool surface = p.layer[i] == 0 || p.layer[i] == layers - 1;
    EXPECT_EQ(z[i], surface ? 5 : 6) << "slot " << i << " layer " << p.layer[i];
  }
  const CoordinationHistogram h = coordination_histogram(z);
  ASSERT_EQ(h.count.size(), 7u);
  EXPECT_EQ(h.count[5], static_cast<std::size_t>(2 * n * n));
  EXPECT_EQ(h.count[6], static_cast<std::size_t>((layers - 2) * n * n));
  EXPECT_EQ(h.count[0] + h.count[1] + h.count[2] + h.count[3] + h.count[4], 0u);
  EXPECT_DOUBLE_EQ(h.fraction(6), (layers - 2.0) / layers);
  EXPECT_DOUBLE_EQ(mean_coordination(z), (2.0 * 5 + (layers - 2.0) * 6) / layers);
}

TEST(AnalysisCoordination, FccInteriorHasTwelve) {
  const int n = 4;
  const int cells_z = 4;
  const Packing p = fcc(n, cells_z);
  const std::vector<int> z = coordination_numbers(p.particles, p.domain);
  const int top = 2 * cells_z - 1;
  for (std::size_t i = 0; i < z.size(); ++i) {
    // A surface sphere keeps its 4 in-plane neighbours and the 4 of one side.
    const bool surface = p.layer[i] == 0 || p.layer[i] == top;
    EXPECT_EQ(z[i], surface ? 8 : 12) << "slot " << i << " layer " << p.layer[i];
  }
  const CoordinationHistogram h = coordination_histogram(z);
  ASSERT_EQ(h.count.size(), 13u);
  EXPECT_EQ(h.count[8], static_cast<std::size_t>(2 * 2 * n * n));
  EXPECT_EQ(h.count[12], static_cast<std::size_t>((2 * cells_z - 2) * 2 * n * n));
}

TEST(AnalysisPorosity, SimpleCubicBoxPorosityIsExact) {
  const int layers = 10;
  const Packing p = simple_cubic(4, layers);
  const Porosity phi = porosity(p.particles, p.domain);
  // The covering box is exactly layers * d high and holds n^2 * layers cells
  // of side d, each with one sphere: 1 - pi/6.
  EXPECT_NEAR(phi.h_top, layers * kD, 1e-12 * kD);
  EXPECT_EQ(phi.base, 0.0);
  EXPECT_NEAR(phi.box, 1.0 - std::numbers::pi / 6.0, 1e-12);
  // The default slab [3 d, h_top - 3 d] spans whole lattice periods (d), so
  // the exact cap volumes give the crystal value as well.
  ASSERT_TRUE(phi.bulk_valid);
  EXPECT_NEAR(phi.slab_lo, 3.0 * kD, 1e-12 * kD);
  EXPECT_NEAR(phi.slab_hi, (layers - 3.0) * kD, 1e-12 * kD);
  EXPECT_NEAR(phi.bulk, 1.0 - std::numbers::pi / 6.0, 1e-12);
  // One stack per column, every top at layers * d: the surface is there,
  // and below it the crystal's value again.
  EXPECT_NEAR(phi.h_surface, layers * kD, 1e-12 * kD);
  EXPECT_NEAR(phi.below_surface, 1.0 - std::numbers::pi / 6.0, 1e-12);
  EXPECT_NEAR(phi.depth, layers, 1e-12);
}

TEST(AnalysisPorosity, SurfaceIsTheMeanColumnTop) {
  // A simple cubic bed of 6 layers, 4 x 4 columns, with one sphere missing
  // from the top layer: the mean of the 16 columns' tops is 6 d - d/16.
  const Packing p = simple_cubic(4, 6);
  Particles holed;
  for (std::size_t s = 0; s + 1 < p.particles.size(); ++s) {
    holed.add(kR, kDensity, p.particles.position[s]);
  }
  const Porosity phi = porosity(holed, p.domain);
  const double h = 6.0 * kD - kD / 16.0;
  EXPECT_NEAR(phi.h_surface, h, 1e-12 * kD);
  // Below it: the 80 spheres of the lower layers whole, the 15 of the top
  // layer less a cap of height d/16 each (pi c^2 (3R - c) / 3).
  const double sphere = std::numbers::pi / 6.0 * kD * kD * kD;
  const double c = kD / 16.0;
  const double cap = std::numbers::pi * c * c * (3.0 * kR - c) / 3.0;
  const double solid = 80.0 * sphere + 15.0 * (sphere - cap);
  EXPECT_NEAR(phi.below_surface, 1.0 - solid / (p.domain.area() * h), 1e-12);
  EXPECT_NEAR(phi.depth, h / kD, 1e-12);
  // A sphere on top of another column lifts that column's top by d: the
  // mean is back at 6 d.
  Particles more = holed;
  more.add(kR, kDensity, {0.5 * kD, 0.5 * kD, kR + 6.0 * kD});
  EXPECT_NEAR(porosity(more, p.domain).h_surface, 6.0 * kD, 1e-12 * kD);
}

TEST(AnalysisPorosity, FccBulkPorosityInAlignedSlab) {
  const Packing p = fcc(3, 8);
  const double exact = 1.0 - std::numbers::pi / (3.0 * std::numbers::sqrt2);
  // The solid fraction profile phi(z) of the crystal repeats every layer
  // spacing a/2, so a slab of whole spacings inside the crystal (away from the
  // missing layers beyond the ends) holds exactly the crystal fraction,
  // whatever its offset: the only error is rounding, hence 1e-12.
  const double spacing = 0.5 * std::numbers::sqrt2 * kD;
  for (const double offset : {0.0, 0.123, 0.5, 0.877}) {
    const double z_lo = kR + (2.0 + offset) * spacing;
    EXPECT_NEAR(slab_porosity(p.particles, p.domain, z_lo, z_lo + 7.0 * spacing), exact, 1e-12)
        << "offset " << offset;
  }
  // A slab that is not a whole number of spacings errs by at most the
  // leftover fraction of a spacing times max|phi - mean phi| <= 0.75 over its
  // thickness; the default-margin slab here is about 5.3 d thick.
  const Porosity phi = porosity(p.particles, p.domain);
  ASSERT_TRUE(phi.bulk_valid);
  const double thickness = phi.slab_hi - phi.slab_lo;
  EXPECT_NEAR(phi.bulk, exact, 0.75 * spacing / thickness);
  // The box porosity is looser than the crystal: the floor and the top layer
  // leave voids.
  EXPECT_GT(phi.box, exact);
}

TEST(AnalysisPorosity, SlabCutsSpheresExactly) {
  // A slab from the centres of the bottom layer up a quarter diameter holds
  // in each d x d column the segment 0 <= t <= R/2 of one sphere:
  // pi (R^3/2 - R^3/24) = 11 pi R^3 / 24 in a volume 4 R^2 * R/2 = 2 R^3.
  // Counting whole spheres by their centres would give nothing like it.
  const Packing p = simple_cubic(4, 3);
  EXPECT_NEAR(slab_porosity(p.particles, p.domain, kR, kR + 0.25 * kD),
              1.0 - 11.0 * std::numbers::pi / 48.0, 1e-12);
  EXPECT_TRUE(std::isnan(slab_porosity(p.particles, p.domain, kR, kR)));
}

TEST(AnalysisPorosity, SlabTooThinIsFlagged) {
  const Packing p = simple_cubic(3, 4);  // 4 d high: no slab with 3 d margins
  const Porosity phi = porosity(p.particles, p.domain);
  EXPECT_FALSE(phi.bulk_valid);
  EXPECT_TRUE(std::isnan(phi.bulk));
  EXPECT_NEAR(phi.box, 1.0 - std::numbers::pi / 6.0, 1e-12);
}

// Indices of the bins with any pair in them.
std::vector<std::size_t> occupied_bins(const Rdf& g) {
  std::vector<std::size_t> bins;
  for (std::size_t k = 0; k < g.pairs.size(); ++k) {
    if (g.pairs[k] > 0) bins.push_back(k);
  }
  return bins;
}

// The lattice distances 1, sqrt 2, sqrt 3 (in d) fall inside bins of width
// 0.03 (not on their edges), and nothing else lies below 1.9.
std::vector<std::size_t> expected_shell_bins() {
  const double width = 0.03;
  std::vector<std::size_t> bins;
  for (const double r : {1.0, std::sqrt(2.0), std::sqrt(3.0)}) {
    bins.push_back(static_cast<std::size_t>(r / width));
  }
  return bins;
}

TEST(AnalysisRdf, SimpleCubicPeaksAtLatticeDistances) {
  const Packing p = simple_cubic(6, 6);
  const double unit = rdf_length_unit(p.particles);
  EXPECT_DOUBLE_EQ(unit, kD);
  const Rdf g = radial_distribution(p.particles, p.domain, unit, 1.9, 0.03);
  ASSERT_TRUE(g.valid);
  EXPECT_EQ(occupied_bins(g), expected_shell_bins());
  // First shell: interior spheres have 6 neighbours, the 2 surface layers 5.
  const std::size_t first = expected_shell_bins()[0];
  EXPECT_EQ(g.pairs[first], static_cast<std::size_t>(36 * (4 * 6 + 2 * 5)));
  EXPECT_GT(g.g[first], 1.0);
  EXPECT_NEAR(g.r_over_unit[first], 1.0, 0.015 + 1e-12);
  EXPECT_NEAR(g.r[first], g.r_over_unit[first] * kD, 1e-18);
}

TEST(AnalysisRdf, FccPeaksAtLatticeDistances) {
  const Packing p = fcc(4, 4);
  const Rdf g = radial_distribution(p.particles, p.domain, rdf_length_unit(p.particles), 1.9, 0.03);
  ASSERT_TRUE(g.valid);
  EXPECT_EQ(occupied_bins(g), expected_shell_bins());
  // The 12 nearest neighbours make the first peak the highest.
  const std::vector<std::size_t> shells = expected_shell_bins();
  EXPECT_GT(g.g[shells[0]], g.g[shells[1]]);
  EXPECT_GT(g.g[shells[0]], g.g[shells[2]]);
}

}  // namespace
}  // namespace finepack
