// The cell-based overlap search against brute force, across periodic faces.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "core/random.hpp"
#include "insertion/overlap_check.hpp"

namespace finepack {
namespace {

std::optional<OverlapPair> brute_force(const std::vector<Vec3>& x, const std::vector<double>& r,
                                       const Domain& dom, double tol) {
  for (std::size_t j = 0; j < x.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const double sum = r[i] + r[j];
      const double dist = norm(dom.minimum_image(x[j] - x[i]));
      if (dist < (1 - tol) * sum) return OverlapPair{i, j, sum - dist};
    }
  }
  return std::nullopt;
}

TEST(InsertionOverlap, FindsPairsAcrossPeriodicFaces) {
  const Domain dom{1.0, 1.0, true};
  const std::vector<double> r = {0.05, 0.05};
  EXPECT_FALSE(find_overlap(std::vector<Vec3>{{0.5, 0.5, 0.5}, {0.61, 0.5, 0.5}}, r, dom));
  const auto across_x = find_overlap(std::vector<Vec3>{{0.02, 0.5, 0.5}, {0.95, 0.5, 0.5}}, r, dom);
  ASSERT_TRUE(across_x);
  EXPECT_NEAR(across_x->overlap, 0.03, 1e-12);
  EXPECT_TRUE(find_overlap(std::vector<Vec3>{{0.5, 0.99, 0.5}, {0.5, 1.05, 0.5}}, r,
                           dom));  // outside the box
  EXPECT_FALSE(find_overlap(std::vector<Vec3>{{0.5, 0.5, 0.5}, {0.5, 0.5, 0.59}}, r, dom,
                            0.2));  // within tolerance
  EXPECT_TRUE(find_overlap(std::vector<Vec3>{{0.5, 0.5, 0.5}, {0.5, 0.5, 0.79}},
                           std::vector<double>{0.05, 0.25}, dom));  // unequal sizes
}

TEST(InsertionOverlap, AgreesWithBruteForce) {
  // Random gases of increasing density in small and tiny boxes (1-2 cells per
  // side exercise the periodic de-duplication).
  for (const double side : {1.0, 0.15, 0.3}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Domain dom{side, 0.8 * side, true};
      std::vector<Vec3> x;
      std::vector<double> r;
      const std::size_t n = 10 + 20 * static_cast<std::size_t>(trial);
      CounterRng rng(static_cast<std::uint64_t>(trial), 77);
      for (std::size_t k = 0; k < n; ++k) {
        x.push_back({rng.uniform01() * side, rng.uniform01() * 0.8 * side, rng.uniform01()});
        r.push_back(0.005 + 0.02 * rng.uniform01());
      }
      const auto expected = brute_force(x, r, dom, 0.0);
      const auto got = find_overlap(x, r, dom);
      ASSERT_EQ(got.has_value(), expected.has_value()) << side << " " << trial;
      if (got) {
        EXPECT_EQ(got->i, expected->i);
        EXPECT_EQ(got->j, expected->j);
        EXPECT_DOUBLE_EQ(got->overlap, expected->overlap);
      }
    }
  }
}

TEST(InsertionOverlap, FloorPenetration) {
  const std::vector<Vec3> x = {{0, 0, 1.0}, {0, 0, 0.09}};
  const std::vector<double> r = {0.1, 0.1};
  EXPECT_EQ(find_floor_penetration(x, r, Domain{1, 1, true}), std::optional<std::size_t>(1));
  EXPECT_FALSE(find_floor_penetration(x, r, Domain{1, 1, true}, 0.2));
  EXPECT_FALSE(find_floor_penetration(x, r, Domain{1, 1, false}));
}

}  // namespace
}  // namespace finepack
