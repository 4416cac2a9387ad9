#include "analysis/force_distribution.hpp"

#include <stdexcept>
#include <string>

namespace finepack {
namespace {

void require_positive(double gravity) {
  if (!(gravity > 0.0)) throw std::invalid_argument("force_samples: gravity must be positive");
}

// A record's contact force (repulsion, damping and friction) and its
// cohesion (Hamaker's force, or JKR's adhesive term, which the recorded
// normal force includes): the two forces z_c and z_v measure.
Vec3 contact_force(const PairRecord& p) {
  return p.normal_force - p.adhesion_force + p.tangential_force;
}
Vec3 cohesion(const PairRecord& p) { return p.vdw_force + p.adhesion_force; }

// The per-contact samples of one record, in a fixed order: z_c on i, z_c on
// j, z_v on i, z_v on j (the sides and kinds that apply). Also adds the
// record's forces to the resultants when given (the force on j is minus the
// recorded force on i).
template <class OnContact, class OnVdw>
void record_samples(const Particles& particles, double gravity, const PairRecord& p,
                    OnContact&& on_contact, OnVdw&& on_vdw) {
  const std::size_t count = particles.size();
  const bool floor = p.with_wall();
  if (p.i >= count || (!floor && p.j >= count)) {
    throw std::invalid_argument("force_samples: pair (" + std::to_string(p.i) + ", " +
                                std::to_string(p.j) + ") names a slot beyond the " +
                                std::to_string(count) + " particles");
  }
  const double weight_i = particles.mass[p.i] * gravity;
  const double weight_j = floor ? 0.0 : particles.mass[p.j] * gravity;
  if (p.contact) {
    const double magnitude = norm(contact_force(p));
    on_contact(magnitude / weight_i);
    if (!floor) on_contact(magnitude / weight_j);
  }
  const double vdw = norm(cohesion(p));
  if (vdw > 0.0) {
    on_vdw(vdw / weight_i);
    if (!floor) on_vdw(vdw / weight_j);
  }
}

// Adds a record's forces to the per-slot resultants; vdw_sum is sized at
// the first vdW force (a run without vdW never needs it).
void add_resultants(const PairRecord& p, std::size_t count, std::vector<Vec3>& contact_sum,
                    std::vector<Vec3>& vdw_sum) {
  const bool floor = p.with_wall();
  if (p.contact) {
    const Vec3 f = contact_force(p);
    contact_sum[p.i] += f;
    if (!floor) contact_sum[p.j] -= f;
  }
  if (const Vec3 c = cohesion(p); norm(c) > 0.0) {
    if (vdw_sum.empty()) vdw_sum.resize(count);
    vdw_sum[p.i] += c;
    if (!floor) vdw_sum[p.j] -= c;
  }
}

// z of particle i's resultant; a particle without vdW forces has none.
double resultant_z(const std::vector<Vec3>& sum, const Particles& particles, std::size_t i,
                   double gravity) {
  return sum.empty() ? 0.0 : norm(sum[i]) / (particles.mass[i] * gravity);
}

}  // namespace

ForceSamples force_samples(const Particles& particles, const std::vector<PairRecord>& pairs,
                           double gravity) {
  require_positive(gravity);
  const std::size_t count = particles.size();
  ForceSamples s;
  std::vector<Vec3> contact_sum(count);
  std::vector<Vec3> vdw_sum;
  for (const PairRecord& p : pairs) {
    record_samples(
        particles, gravity, p, [&](double z) { s.contact_zc.push_back(z); },
        [&](double z) { s.contact_zv.push_back(z); });
    add_resultants(p, count, contact_sum, vdw_sum);
  }
  s.particle_zc.resize(count);
  s.particle_zv.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    s.particle_zc[i] = resultant_z(contact_sum, particles, i, gravity);
    s.particle_zv[i] = resultant_z(vdw_sum, particles, i, gravity);
  }
  return s;
}

ForceDistributions force_distributions(const ForceSamples& samples,
                                       const ForceHistogramOptions& options) {
  return {density_histogram(samples.contact_zc, options.bins, options.zc_max),
          density_histogram(samples.contact_zv, options.bins, options.zv_max),
          density_histogram(samples.particle_zc, options.bins, options.zc_max),
          density_histogram(samples.particle_zv, options.bins, options.zv_max)};
}

ForceDistributions force_distributions(const Particles& particles,
                                       const std::vector<PairRecord>& pairs, double gravity,
                                       const ForceHistogramOptions& options) {
  ForceDistributionBuilder b(particles, gravity, options);
  for (const PairRecord& p : pairs) b.survey(p);
  b.end_survey();
  for (const PairRecord& p : pairs) b.bin(p);
  return b.finish();
}

ForceDistributionBuilder::ForceDistributionBuilder(const Particles& particles, double gravity,
                                                   const ForceHistogramOptions& options)
    : particles_(particles),
      gravity_(gravity),
      contact_zc_(options.bins, options.zc_max),
      contact_zv_(options.bins, options.zv_max),
      particle_zc_(options.bins, options.zc_max),
      particle_zv_(options.bins, options.zv_max) {
  require_positive(gravity);
  contact_sum_.resize(particles.size());
}

void ForceDistributionBuilder::survey(const PairRecord& record) {
  record_samples(
      particles_, gravity_, record, [this](double z) { contact_zc_.survey(z); },
      [this](double z) { contact_zv_.survey(z); });
  add_resultants(record, particles_.size(), contact_sum_, vdw_sum_);
  ++records_;
}

void ForceDistributionBuilder::end_survey() {
  contact_zc_.end_survey();
  contact_zv_.end_survey();
  // The per-particle series are complete: both passes over them now.
  const std::size_t count = particles_.size();
  for (std::size_t i = 0; i < count; ++i) {
    particle_zc_.survey(resultant_z(contact_sum_, particles_, i, gravity_));
    particle_zv_.survey(resultant_z(vdw_sum_, particles_, i, gravity_));
  }
  particle_zc_.end_survey();
  particle_zv_.end_survey();
  for (std::size_t i = 0; i < count; ++i) {
    particle_zc_.bin(resultant_z(contact_sum_, particles_, i, gravity_));
    particle_zv_.bin(resultant_z(vdw_sum_, particles_, i, gravity_));
  }
  std::vector<Vec3>().swap(contact_sum_);
  std::vector<Vec3>().swap(vdw_sum_);
}

void ForceDistributionBuilder::bin(const PairRecord& record) {
  record_samples(
      particles_, gravity_, record, [this](double z) { contact_zc_.bin(z); },
      [this](double z) { contact_zv_.bin(z); });
}

ForceDistributions ForceDistributionBuilder::finish() {
  return {contact_zc_.finish(), contact_zv_.finish(), particle_zc_.finish(), particle_zv_.finish()};
}

}  // namespace finepack
