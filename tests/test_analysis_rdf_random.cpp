// Normalisation of the RDF (docs/PHYSICS.md section 8): an ideal gas has g = 1 at
// every r, in a slab bounded in z only if the finite-height correction is
// right; and the choice of the length unit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "analysis/rdf.hpp"
#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {
namespace {

// Uniform double in [0, 1) from the top 53 bits: the same on every library.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

TEST(AnalysisRdf, UniformPointsGiveOneWithHeightCorrection) {
  Domain domain;
  domain.lx = domain.ly = 1e-3;
  const double height = 0.5e-3;
  std::mt19937_64 rng(20240611);
  Particles p;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    p.add(1e-6, 2500, {domain.lx * uniform(rng), domain.ly * uniform(rng), height * uniform(rng)});
  }
  const double unit = 1e-4;
  const Rdf g = radial_distribution(p, domain, unit, 4.5, 0.1);
  ASSERT_TRUE(g.valid);
  ASSERT_EQ(g.g.size(), 45u);
  // Up to r = 0.89 H the shells reach far out of the slab: without the
  // correction g would fall to about 1 - r / (2H) = 0.55 at the last bin.
  // With it the expectation is 1 (up to the O(1/N) difference between the
  // measured and the true slab height); the spread is Poisson-like: the
  // bin at r = 1.05e-4 m holds about 3.1e4 pairs (0.6 %), the smallest used
  // bin (r = 0.55e-4 m) about 9e3 (1.1 %), so 5 % is over 4 standard
  // deviations for every bin (the largest deviation over six seeds was
  // 1.6 %), and the mean over the 40 bins is held to 1 % (seen: <= 0.33 %).
  double sum = 0.0;
  int used = 0;
  for (std::size_t k = 0; k < g.g.size(); ++k) {
    if (g.r_over_unit[k] < 0.5) continue;
    EXPECT_NEAR(g.g[k], 1.0, 0.05) << "r / unit = " << g.r_over_unit[k];
    sum += g.g[k];
    ++used;
  }
  EXPECT_NEAR(sum / used, 1.0, 0.01);
}

TEST(AnalysisRdf, SingleLayerIsFlaggedInvalid) {
  Domain domain;
  domain.lx = domain.ly = 1e-3;
  Particles p;
  p.add(2e-5, 2500, {1e-4, 1e-4, 2e-5});
  p.add(2e-5, 2500, {2e-4, 1e-4, 2e-5});
  const Rdf g = radial_distribution(p, domain, 4e-5, 3.0, 0.1);
  EXPECT_FALSE(g.valid);
  EXPECT_TRUE(std::isnan(g.g[0]));
  EXPECT_EQ(g.r.size(), 30u);
  EXPECT_THROW((void)radial_distribution(p, domain, 4e-5, 20.0, 0.1), std::invalid_argument);
  EXPECT_THROW((void)radial_distribution(p, domain, 4e-5, 3.0, 0.0), std::invalid_argument);
  // Rounding r_max up to whole bins never crosses half the box (12.5 units):
  // 12.49 with width 0.2 gives 62 bins (12.4), not 63 (12.6).
  EXPECT_EQ(radial_distribution(p, domain, 4e-5, 12.49, 0.2).r.size(), 62u);
  EXPECT_EQ(radial_distribution(p, domain, 4e-5, 12.3, 0.2).r.size(), 62u);
}

TEST(AnalysisRdf, LengthUnitIsDiameterOrSmallestRadius) {
  Particles mono;
  mono.add(25e-6, 2500, {});
  mono.add(25e-6 * (1.0 + 1e-13), 2500, {});  // equal within 1e-12 relative
  EXPECT_DOUBLE_EQ(rdf_length_unit(mono), 50e-6);

  Particles bimodal;
  bimodal.add(50e-6, 2500, {});
  bimodal.add(25e-6, 2500, {});
  bimodal.add(50e-6, 2500, {});
  EXPECT_DOUBLE_EQ(rdf_length_unit(bimodal), 25e-6);

  Particles close;
  close.add(25e-6, 2500, {});
  close.add(25e-6 * (1.0 + 1e-9), 2500, {});  // Gaussian-like spread: not monosized
  EXPECT_DOUBLE_EQ(rdf_length_unit(close), 25e-6);

  EXPECT_THROW((void)rdf_length_unit(Particles{}), std::invalid_argument);
}

}  // namespace
}  // namespace finepack
