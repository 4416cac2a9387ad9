// The stepping force path (ForceField::compute_and_kick: packed pairs, a
// branch-free vectorised kernel, fused closing half kick) against the
// per-pair reference (ForceField::compute followed by half_kick), on a hot
// dense gas over a floor with many contacts, sliding and stored history, for
// each combination of the laws that changes the kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine_fixtures.hpp"
#include "integrate/velocity_verlet.hpp"

namespace finepack {
namespace {

struct Variant {
  std::string name;
  bool vdw;
  RollingMode rolling;
  bool tangential;
  bool damping;
};

double largest(const std::vector<Vec3>& a) {
  double m = 0.0;
  for (const Vec3& x : a) m = std::max(m, norm(x));
  return m;
}

// Largest difference between two vector series, over the largest magnitude.
double relative_gap(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, norm(a[i] - b[i]));
  return gap / std::max(largest(a), 1e-300);
}

class PipelineAgreesWithReference : public ::testing::TestWithParam<Variant> {};

TEST_P(PipelineAgreesWithReference, ForcesKickAndHistory) {
  const Variant& var = GetParam();
  ForceSettings f = testing::paper_forces(5e-8);
  f.laws.vdw = var.vdw;
  f.laws.rolling_mode = var.rolling;
  f.laws.tangential = var.tangential;
  f.laws.damping = var.damping;
  const double spacing = 52e-6;
  Domain domain;
  domain.lx = domain.ly = 6 * spacing;
  domain.floor = true;
  Simulation sim(testing::random_gas(6, 6, 6, spacing, 24e-6, 25.9e-6, 0.3, 11), domain, f, {});
  for (int s = 0; s < 1500; ++s) sim.step();

  Particles a = sim.particles();
  VerletList list_a = sim.neighbors();
  // Give every fifth contact a history with a large normal component, so the
  // kernel's exact tilt form runs beside its series (contact_kernel.hpp).
  std::size_t tilted = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::uint32_t k = list_a.row_begin(i); k < list_a.row_end(i); ++k) {
      if (!list_a.touching[k] || k % 5 != 0) continue;
      const Vec3 d = domain.minimum_image(a.position[i] - a.position[list_a.partner(k)]);
      list_a.shear[k] += (0.3 * norm(list_a.shear[k]) / norm(d)) * d;
      ++tilted;
    }
  }
  Particles b = a;
  VerletList list_b = list_a;

  ForceField reference(f), fast(f);
  const ForceStats ref = reference.compute(a, domain, list_a, f.dt);
  half_kick(a, f.dt);
  const ForceStats got = fast.compute_and_kick(b, domain, list_b);

  // The test needs every path: contacts, sliding ones, the floor, tilts.
  ASSERT_GT(ref.contacts, 20u);
  ASSERT_GT(ref.floor_contacts, 0u);
  ASSERT_GT(tilted, 0u);
  if (var.tangential) {
    ASSERT_GT(ref.sliding, 0u);
  }
  if (var.vdw) {
    ASSERT_GT(ref.vdw_pairs, ref.contacts);
  }

  EXPECT_EQ(got.contacts, ref.contacts);
  EXPECT_EQ(got.floor_contacts, ref.floor_contacts);
  EXPECT_EQ(got.vdw_pairs, ref.vdw_pairs);
  EXPECT_EQ(got.clamped, ref.clamped);
  EXPECT_EQ(got.sliding, ref.sliding);
  EXPECT_NEAR(got.max_overlap_ratio, ref.max_overlap_ratio, 1e-12 * ref.max_overlap_ratio);
  EXPECT_EQ(list_b.touching, list_a.touching);

  // Same formulas with other roundings (merged divisions, the tilt series,
  // another summation order): they agree to a few ulps of the largest term
  // times the cancellation in a particle's sum of forces. 1e-10 is six orders
  // above that and far below any difference in a law, which would be O(1).
  constexpr double kTol = 1e-10;
  EXPECT_LT(relative_gap(a.force, b.force), kTol);
  EXPECT_LT(relative_gap(a.torque, b.torque), kTol);
  EXPECT_LT(relative_gap(a.velocity, b.velocity), kTol);
  EXPECT_LT(relative_gap(a.omega, b.omega), kTol);
  EXPECT_LT(relative_gap(list_a.shear, list_b.shear), kTol);
  EXPECT_LT(relative_gap(list_a.floor_shear, list_b.floor_shear), kTol);
}

INSTANTIATE_TEST_SUITE_P(
    Laws, PipelineAgreesWithReference,
    ::testing::Values(Variant{"paper", true, RollingMode::kAbsolute, true, true},
                      Variant{"no_vdw", false, RollingMode::kAbsolute, true, true},
                      Variant{"relative_rolling", true, RollingMode::kRelative, true, true},
                      Variant{"relative_no_vdw", false, RollingMode::kRelative, true, true},
                      Variant{"no_tangential", true, RollingMode::kAbsolute, false, true},
                      Variant{"no_damping", false, RollingMode::kAbsolute, true, false}),
    [](const ::testing::TestParamInfo<Variant>& info) { return info.param.name; });

}  // namespace
}  // namespace finepack
