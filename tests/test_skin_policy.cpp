// The automatic Verlet skin (src/neighbor/skin_policy.hpp): the rule itself,
// and that a list whose skin changes at every rebuild still holds every
// interacting pair, with the same bits for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "engine_fixtures.hpp"

namespace finepack {
namespace {

using testing::paper_forces;
using testing::random_gas;

SkinPolicy automatic_skin() {
  SkinPolicy s;
  s.automatic = true;
  s.diameter = 50e-6;
  s.max_skin = 0.2 * s.diameter;
  s.min_skin = 0.005 * s.diameter;
  return s;
}

TEST(SkinPolicy, FixedUnlessAutomatic) {
  SkinPolicy s = automatic_skin();
  s.automatic = false;
  EXPECT_EQ(s.choose(0.0, 1e-7), s.max_skin);
  EXPECT_EQ(s.choose(100.0, 1e-7), s.max_skin);
}

TEST(SkinPolicy, GrowsAsTheSquareRootOfTheStepDisplacementWithinItsBounds) {
  const SkinPolicy s = automatic_skin();
  EXPECT_EQ(s.choose(0.0, 1e-7), s.min_skin);    // at rest: the smallest
  EXPECT_EQ(s.choose(100.0, 1e-7), s.max_skin);  // very fast: the largest
  const double u = 0.015 * 1e-7;                 // the dilute fall: ~0.015 d
  EXPECT_NEAR(s.choose(0.015, 1e-7), std::sqrt(SkinPolicy::kCostRatio * s.diameter * u), 1e-18);
  EXPECT_NEAR(s.choose(4 * 0.015, 1e-7) / s.choose(0.015, 1e-7), 2.0, 1e-12);
}

Simulation falling_gas(const SkinPolicy& skin) {
  const double spacing = 52e-6;
  NeighborSettings n;
  n.skin = skin;
  Domain d;
  d.lx = d.ly = 6 * spacing;
  d.floor = true;
  return Simulation(random_gas(6, 6, 6, spacing, 24e-6, 25.9e-6, 0.3, 5), d, paper_forces(5e-8), n);
}

TEST(SkinPolicy, ListWithAChangingSkinHoldsEveryInteractingPair) {
  Simulation sim = falling_gas(automatic_skin());
  std::vector<double> skins;
  std::size_t checked = 0;
  for (int stretch = 0; stretch < 40; ++stretch) {
    sim.advance(100);
    if (skins.empty() || skins.back() != sim.neighbors().skin())
      skins.push_back(sim.neighbors().skin());
    // Every pair within its interaction range must have an entry.
    const Particles& p = sim.particles();
    const double reach = sim.neighbors().reach();
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      for (std::uint32_t j = i + 1; j < p.size(); ++j) {
        const double gap = norm(sim.domain().minimum_image(p.position[i] - p.position[j])) -
                           p.radius[i] - p.radius[j];
        if (gap < reach) {
          ++checked;
          EXPECT_GE(sim.neighbors().find(i, j), 0)
              << "pair " << i << "-" << j << " at step " << sim.steps();
        }
      }
    }
  }
  EXPECT_GT(skins.size(), 3u) << "the skin should change from rebuild to rebuild";
  EXPECT_GT(checked, 100u) << "the test needs interacting pairs";
  EXPECT_EQ(sim.history_lost(), 0u);
}

TEST(SkinPolicy, AutomaticSkinIsBitIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  std::vector<HotArray<Vec3>> xs;
  std::vector<std::size_t> builds;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation sim = falling_gas(automatic_skin());
    for (int stretch = 0; stretch < 8; ++stretch) sim.advance(250);
    xs.push_back(sim.particles().position);
    builds.push_back(sim.rebuilds());
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(builds[0], builds[1]);
  EXPECT_TRUE(xs[0] == xs[1]);
}

}  // namespace
}  // namespace finepack
