// Force distributions of a packing (docs/PHYSICS.md section 8): the contact force
// z_c = |F_n + F_t| / (m g) and the van der Waals force z_v = |F_vdw| / (m g),
// each over the weight of the particle it acts on, as probability densities.
// Under JKR the cohesion is JKR's adhesive term (PairRecord::adhesion_force):
// z_v measures it, and z_c the normal force without it plus the friction.
// The paper does not say whether it counts per contact or per particle
// ([choice]), so both are produced:
//
//  - per contact: every pair record gives one sample for each particle side,
//    normalised by that particle's weight (the floor side has none): two
//    samples per sphere-sphere pair, one per floor pair. z_c counts records
//    in contact (overlap > 0); z_v counts every record with a nonzero vdW
//    force, including those acting across a gap.
//  - per particle: the magnitude of the resultant (vector sum) of the contact
//    forces on the particle, and separately of its vdW forces, over its own
//    weight; particles without contacts give z_c = 0 and are included.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "analysis/histogram.hpp"
#include "state/pair_record.hpp"
#include "state/particles.hpp"

namespace finepack {

struct ForceSamples {
  std::vector<double> contact_zc;   // per contact side
  std::vector<double> contact_zv;   // per interacting pair side
  std::vector<double> particle_zc;  // per particle (slot order)
  std::vector<double> particle_zv;  // per particle (slot order)
};

// Samples from the pair records of one force evaluation (forces on i by j,
// each pair once). gravity is |g| in m/s^2. Throws std::invalid_argument for
// a non-positive gravity or a record naming a slot outside the particles.
[[nodiscard]] ForceSamples force_samples(const Particles& particles,
                                         const std::vector<PairRecord>& pairs, double gravity);

struct ForceHistogramOptions {
  std::size_t bins = 50;
  // Upper end of the z_c (z_v) bins, shared by the per-contact and the
  // per-particle series; unset: each series' 99.9th percentile, rounded up
  // to 1, 2 or 5 x 10^k (histogram.hpp).
  std::optional<double> zc_max;
  std::optional<double> zv_max;
};

struct ForceDistributions {
  DensityHistogram contact_zc;
  DensityHistogram contact_zv;
  DensityHistogram particle_zc;
  DensityHistogram particle_zv;
};

[[nodiscard]] ForceDistributions force_distributions(const ForceSamples& samples,
                                                     const ForceHistogramOptions& options = {});

[[nodiscard]] ForceDistributions force_distributions(const Particles& particles,
                                                     const std::vector<PairRecord>& pairs,
                                                     double gravity,
                                                     const ForceHistogramOptions& options = {});

// The same distributions from two passes over a stream of pair records (an
// evaluation can be repeated: Simulation::for_each_pair), holding no
// samples and no records: survey() sees every record, then bin() the same
// records in the same order. Between them it holds the two resultants per
// particle (48 B per particle); the per-particle series are done once the
// survey ends. Throws std::invalid_argument as force_samples does.
class ForceDistributionBuilder {
 public:
  ForceDistributionBuilder(const Particles& particles, double gravity,
                           const ForceHistogramOptions& options = {});

  void survey(const PairRecord& record);
  // Called once, between the passes.
  void end_survey();
  void bin(const PairRecord& record);
  [[nodiscard]] std::size_t records_surveyed() const { return records_; }
  [[nodiscard]] ForceDistributions finish();

 private:
  const Particles& particles_;
  double gravity_;
  std::size_t records_ = 0;
  std::vector<Vec3> contact_sum_;  // per slot: resultant of the contact forces
  std::vector<Vec3> vdw_sum_;      // per slot, sized at the first vdW force
  DensityHistogramBuilder contact_zc_, contact_zv_, particle_zc_, particle_zv_;
};

}  // namespace finepack
