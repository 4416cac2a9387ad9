// Force distributions P(z_c), P(z_v) per contact and per particle
// (docs/PHYSICS.md section 8), and the density histograms behind them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "analysis/force_distribution.hpp"
#include "analysis/histogram.hpp"
#include "state/pair_record.hpp"
#include "state/particles.hpp"

namespace finepack {
namespace {

constexpr double kG = 9.81;

PairRecord record(std::uint32_t i, std::uint32_t j, double overlap, Vec3 fn, Vec3 ft, Vec3 fv) {
  PairRecord p;
  p.i = i;
  p.j = j;
  p.overlap = overlap;
  p.normal_force = fn;
  p.tangential_force = ft;
  p.vdw_force = fv;
  p.contact = overlap > 0.0;
  return p;
}

// Four spheres: 0 on the floor under 1, 1 between 0 and 2, 3 alone; 2 has a
// vdW partner (3) across a gap.
struct Case {
  Particles particles;
  std::vector<PairRecord> pairs;
  double w[4];  // weights m g
};

Case small_case() {
  Case c;
  c.particles.add(25e-6, 2500, {0, 0, 25e-6});
  c.particles.add(40e-6, 2500, {0, 0, 90e-6});
  c.particles.add(25e-6, 2500, {0, 0, 155e-6});
  c.particles.add(30e-6, 2500, {0, 70e-6, 155e-6});
  for (int i = 0; i < 4; ++i) c.w[i] = c.particles.mass[static_cast<std::size_t>(i)] * kG;
  const double w1 = c.w[1];
  c.pairs = {
      // floor carries 0 (3 weights on it: normal up, vdW down)
      record(0, PairRecord::kFloor, 1e-9, {0, 0, 3 * w1}, {0, 0, 0}, {0, 0, -0.5 * w1}),
      // 1 on 0: force on 0 is down, with a sideways friction part
      record(0, 1, 2e-9, {0, 0, -2 * w1}, {0.1 * w1, 0, 0}, {0, 0, 0.2 * w1}),
      // 2 on 1
      record(1, 2, 1e-9, {0, 0, -w1}, {0, 0, 0}, {0, 0, 0.1 * w1}),
      // 2 and 3 across a gap: vdW only, no contact force
      record(2, 3, -5e-9, {0, 0, 0}, {0, 0, 0}, {0, 0.05 * w1, 0}),
  };
  return c;
}

TEST(AnalysisForceDistribution, PerContactSamples) {
  const Case c = small_case();
  const ForceSamples s = force_samples(c.particles, c.pairs, kG);
  // Two sphere-sphere contacts give two samples each, the floor one.
  ASSERT_EQ(s.contact_zc.size(), 2u * 2u + 1u);
  const double w1 = c.w[1];
  EXPECT_DOUBLE_EQ(s.contact_zc[0], 3 * w1 / c.w[0]);
  EXPECT_DOUBLE_EQ(s.contact_zc[1], std::hypot(2.0, 0.1) * w1 / c.w[0]);  // side i
  EXPECT_DOUBLE_EQ(s.contact_zc[2], std::hypot(2.0, 0.1) * w1 / c.w[1]);  // side j
  EXPECT_DOUBLE_EQ(s.contact_zc[3], w1 / c.w[1]);
  EXPECT_DOUBLE_EQ(s.contact_zc[4], w1 / c.w[2]);
  // Every record has a vdW force, the gap pair included: 1 + 3 * 2 samples.
  ASSERT_EQ(s.contact_zv.size(), 1u + 3u * 2u);
  EXPECT_DOUBLE_EQ(s.contact_zv[5], 0.05 * w1 / c.w[2]);
  EXPECT_DOUBLE_EQ(s.contact_zv[6], 0.05 * w1 / c.w[3]);
}

TEST(AnalysisForceDistribution, PerParticleResultants) {
  const Case c = small_case();
  const ForceSamples s = force_samples(c.particles, c.pairs, kG);
  ASSERT_EQ(s.particle_zc.size(), 4u);
  ASSERT_EQ(s.particle_zv.size(), 4u);
  const double w1 = c.w[1];
  // 0: floor (0, 0, 3) plus from 1 (0.1, 0, -2) -> (0.1, 0, 1) w1.
  EXPECT_DOUBLE_EQ(s.particle_zc[0], std::hypot(0.1, 1.0) * w1 / c.w[0]);
  // 1: minus the 0-1 force (-0.1, 0, 2) plus from 2 (0, 0, -1) -> (-0.1, 0, 1).
  EXPECT_DOUBLE_EQ(s.particle_zc[1], std::hypot(0.1, 1.0) * w1 / c.w[1]);
  EXPECT_DOUBLE_EQ(s.particle_zc[2], w1 / c.w[2]);
  EXPECT_EQ(s.particle_zc[3], 0.0);  // no contact: counted as 0
  // vdW: 0 gets (0, 0, -0.5 + 0.2); 1 gets -0.2 + 0.1; 2 gets -0.1 and (0, 0.05, 0).
  EXPECT_NEAR(s.particle_zv[0], 0.3 * w1 / c.w[0], 1e-12);
  EXPECT_NEAR(s.particle_zv[1], 0.1 * w1 / c.w[1], 1e-12);
  EXPECT_NEAR(s.particle_zv[2], std::hypot(0.1, 0.05) * w1 / c.w[2], 1e-12);
  EXPECT_NEAR(s.particle_zv[3], 0.05 * w1 / c.w[3], 1e-12);
}

// Under JKR the recorded normal force holds the adhesive term, which
// counts as cohesion (z_v) and not as contact force (z_c).
TEST(AnalysisForceDistribution, JkrAdhesionIsCohesionNotContact) {
  Particles particles;
  particles.add(25e-6, 2500, {0, 0, 25e-6});
  particles.add(25e-6, 2500, {0, 0, 75e-6});
  const double w = particles.mass[0] * kG;
  // On 0 from 1: elastic repulsion 5 w down the line (-z), adhesion 3 w
  // toward 1 (+z), friction 1 w along x; the recorded normal force is net.
  PairRecord r = record(0, 1, 1e-9, {0, 0, -5 * w + 3 * w}, {w, 0, 0}, {0, 0, 0});
  r.adhesion_force = {0, 0, 3 * w};
  const ForceSamples s = force_samples(particles, {r}, kG);
  ASSERT_EQ(s.contact_zc.size(), 2u);
  ASSERT_EQ(s.contact_zv.size(), 2u);
  EXPECT_DOUBLE_EQ(s.contact_zc[0], std::hypot(5.0, 1.0));
  EXPECT_DOUBLE_EQ(s.contact_zv[0], 3.0);
  EXPECT_DOUBLE_EQ(s.particle_zc[0], std::hypot(5.0, 1.0));
  EXPECT_DOUBLE_EQ(s.particle_zv[1], 3.0);
}

TEST(AnalysisForceDistribution, RejectsBadInput) {
  const Case c = small_case();
  EXPECT_THROW((void)force_samples(c.particles, c.pairs, 0.0), std::invalid_argument);
  std::vector<PairRecord> bad = c.pairs;
  bad.push_back(record(1, 7, 1e-9, {}, {}, {}));
  EXPECT_THROW((void)force_samples(c.particles, bad, kG), std::invalid_argument);
}

// A random pile of pair records: every density integrates to 1 over its
// range plus the share cut off above it, and the sample counts follow the
// record counts.
TEST(AnalysisForceDistribution, DensitiesIntegrateToOne) {
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> tail(1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles particles;
  const std::uint32_t n = 400;
  for (std::uint32_t i = 0; i < n; ++i) particles.add(i % 2 ? 25e-6 : 40e-6, 2500, {});
  const double w = particles.mass[0] * kG;
  std::vector<PairRecord> pairs;
  std::size_t sphere_contacts = 0;
  std::size_t floor_contacts = 0;
  for (std::uint32_t k = 0; k < 3000; ++k) {
    const std::uint32_t i = static_cast<std::uint32_t>(rng() % n);
    const bool floor = k % 10 == 0;
    const std::uint32_t j = floor ? PairRecord::kFloor : (i + 1 + rng() % (n - 1)) % n;
    const bool contact = k % 3 != 0;
    const Vec3 fn = contact ? Vec3{0, 0, 20 * w * tail(rng)} : Vec3{};
    const Vec3 ft = contact ? Vec3{w * u(rng), w * u(rng), 0} : Vec3{};
    pairs.push_back(record(i, j, contact ? 1e-9 : -1e-9, fn, ft, {0, 0, 3 * w * tail(rng)}));
    if (contact) ++(floor ? floor_contacts : sphere_contacts);
  }

  const ForceSamples s = force_samples(particles, pairs, kG);
  EXPECT_EQ(s.contact_zc.size(), 2 * sphere_contacts + floor_contacts);
  EXPECT_EQ(s.contact_zv.size(), 2 * (pairs.size() - pairs.size() / 10) + pairs.size() / 10);

  // Automatic ranges: at most 0.1 % of the samples above z_max.
  const ForceDistributions automatic = force_distributions(s, {});
  for (const DensityHistogram* h : {&automatic.contact_zc, &automatic.contact_zv,
                                    &automatic.particle_zc, &automatic.particle_zv}) {
    ASSERT_EQ(h->density.size(), 50u);
    const double cut = static_cast<double>(h->outside_range) / static_cast<double>(h->samples);
    EXPECT_LE(cut, 1e-3);
    EXPECT_NEAR(h->integral() + cut, 1.0, 1e-12);
    EXPECT_GE(h->z_max, h->centre.back());
  }
  EXPECT_EQ(automatic.particle_zc.samples, n);

  // Ranges covering every sample: the integral itself is 1.
  ForceHistogramOptions wide;
  wide.bins = 37;
  wide.zc_max = std::fmax(automatic.contact_zc.max, automatic.particle_zc.max);
  wide.zv_max = std::fmax(automatic.contact_zv.max, automatic.particle_zv.max);
  const ForceDistributions all = force_distributions(particles, pairs, kG, wide);
  for (const DensityHistogram* h :
       {&all.contact_zc, &all.contact_zv, &all.particle_zc, &all.particle_zv}) {
    EXPECT_EQ(h->outside_range, 0u);
    EXPECT_NEAR(h->integral(), 1.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(all.contact_zc.z_max, *wide.zc_max);
  EXPECT_DOUBLE_EQ(all.contact_zc.bin_width, *wide.zc_max / 37.0);
}

TEST(AnalysisHistogram, QuantileRoundingAndStats) {
  EXPECT_DOUBLE_EQ(round_up_125(0.7), 1.0);
  EXPECT_DOUBLE_EQ(round_up_125(1.0), 1.0);
  EXPECT_DOUBLE_EQ(round_up_125(1.01), 2.0);
  EXPECT_DOUBLE_EQ(round_up_125(3.0), 5.0);
  EXPECT_DOUBLE_EQ(round_up_125(7.0), 10.0);
  EXPECT_DOUBLE_EQ(round_up_125(100.0), 100.0);
  EXPECT_NEAR(round_up_125(0.0123), 0.02, 1e-15);
  EXPECT_EQ(round_up_125(0.0), 0.0);

  std::vector<double> v;
  for (int i = 1; i <= 1000; ++i) v.push_back(i);
  EXPECT_EQ(quantile(v, 0.999), 999.0);
  EXPECT_EQ(quantile(v, 1.0), 1000.0);
  EXPECT_EQ(quantile(v, 0.0), 1.0);

  // z = z_max falls in the last bin; mean and max over all samples.
  const DensityHistogram h = density_histogram({0.0, 1.0, 2.0, 4.0, 9.0}, 4, 4.0);
  EXPECT_EQ(h.outside_range, 1u);
  EXPECT_DOUBLE_EQ(h.density[3], 1.0 / (5.0 * 1.0));
  EXPECT_DOUBLE_EQ(h.density[0], 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(h.mean, 16.0 / 5.0);
  EXPECT_DOUBLE_EQ(h.max, 9.0);
  EXPECT_DOUBLE_EQ(h.centre[0], 0.5);

  const DensityHistogram empty = density_histogram({}, 10);
  EXPECT_EQ(empty.samples, 0u);
  EXPECT_TRUE(std::isnan(empty.mean));
  EXPECT_EQ(empty.integral(), 0.0);
  EXPECT_THROW((void)density_histogram(v, 0), std::invalid_argument);
}

// The streamed range equals the rounded nearest-rank quantile of the whole
// table, also where samples sit exactly on a 1-2-5 value or just beside it
// and where the quantile's rank falls at the edge between two rounded values.
TEST(AnalysisHistogram, StreamedRangeIsTheRoundedQuantile) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-6.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> v;
    const std::size_t n = 1 + rng() % 3000;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = std::pow(10.0, exponent(rng));
      switch (rng() % 5) {
        case 0:
          v.push_back(round_up_125(x));
          break;  // on a 1-2-5 value
        case 1:
          v.push_back(std::nextafter(round_up_125(x), 0.0));
          break;  // just below one
        case 2:
          v.push_back(0.0);
          break;
        default:
          v.push_back(x);
      }
    }
    const double expected = round_up_125(quantile(v, kAutoRangeQuantile));
    const DensityHistogram h = density_histogram(v, 20);
    ASSERT_EQ(h.z_max, expected > 0.0 ? expected : 1.0)
        << "trial " << trial << ", " << n << " samples";
  }
  // Every sample 0: the range falls back to 1.
  EXPECT_EQ(density_histogram(std::vector<double>(10, 0.0), 5).z_max, 1.0);
}

TEST(AnalysisHistogram, BuilderRejectsPassesThatDisagree) {
  DensityHistogramBuilder b(4);
  b.survey(1.0);
  b.survey(2.0);
  b.end_survey();
  b.bin(1.0);
  EXPECT_THROW((void)b.finish(), std::logic_error);
  DensityHistogramBuilder unsurveyed(4, 1.0);
  unsurveyed.bin(0.5);
  EXPECT_THROW((void)unsurveyed.finish(), std::logic_error);
}

// Two passes over a stream give, bit for bit, the histograms of the sample
// tables (force_samples), automatic ranges included.
TEST(AnalysisForceDistribution, StreamedEqualsTables) {
  const Case c = small_case();
  const ForceDistributions table = force_distributions(force_samples(c.particles, c.pairs, kG), {});
  ForceDistributionBuilder b(c.particles, kG, {});
  for (const PairRecord& r : c.pairs) b.survey(r);
  EXPECT_EQ(b.records_surveyed(), c.pairs.size());
  b.end_survey();
  for (const PairRecord& r : c.pairs) b.bin(r);
  const ForceDistributions streamed = b.finish();
  const DensityHistogram* t[] = {&table.contact_zc, &table.contact_zv, &table.particle_zc,
                                 &table.particle_zv};
  const DensityHistogram* s[] = {&streamed.contact_zc, &streamed.contact_zv, &streamed.particle_zc,
                                 &streamed.particle_zv};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s[k]->samples, t[k]->samples) << k;
    EXPECT_EQ(s[k]->z_max, t[k]->z_max) << k;
    EXPECT_EQ(s[k]->density, t[k]->density) << k;
    EXPECT_EQ(s[k]->mean, t[k]->mean) << k;
    EXPECT_EQ(s[k]->max, t[k]->max) << k;
  }
  EXPECT_GT(streamed.contact_zv.samples, 0u);
}

}  // namespace
}  // namespace finepack
