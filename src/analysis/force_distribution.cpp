#include "analysis/force_distribution.hpp"

#include <stdexcept>
#include <string>

namespace finepack {

ForceSamples force_samples(const Particles& particles, const std::vector<PairRecord>& pairs,
                           double gravity) {
  if (!(gravity > 0.0)) throw std::invalid_argument("force_samples: gravity must be positive");
  const std::size_t count = particles.size();
  ForceSamples s;
  // Room for exactly the samples to come (each sphere-sphere pair gives one
  // per sphere): reserving two per record for both kinds held, without vdW,
  // 16 B per record for z_v samples that never come.
  std::size_t contact_samples = 0, vdw_samples = 0;
  for (const PairRecord& p : pairs) {
    const std::size_t sides = p.with_floor() ? 1 : 2;
    if (p.in_contact()) contact_samples += sides;
    if (norm(p.vdw_force) > 0.0) vdw_samples += sides;
  }
  s.contact_zc.reserve(contact_samples);
  s.contact_zv.reserve(vdw_samples);
  // Resultants per slot; the force on j is minus the recorded force on i.
  std::vector<Vec3> contact_sum(count);
  std::vector<Vec3> vdw_sum(count);

  for (const PairRecord& p : pairs) {
    const bool floor = p.with_floor();
    if (p.i >= count || (!floor && p.j >= count)) {
      throw std::invalid_argument("force_samples: pair (" + std::to_string(p.i) + ", " +
                                  std::to_string(p.j) + ") names a slot beyond the " +
                                  std::to_string(count) + " particles");
    }
    const double weight_i = particles.mass[p.i] * gravity;
    const double weight_j = floor ? 0.0 : particles.mass[p.j] * gravity;

    if (p.in_contact()) {
      const Vec3 f = p.normal_force + p.tangential_force;
      const double magnitude = norm(f);
      s.contact_zc.push_back(magnitude / weight_i);
      contact_sum[p.i] += f;
      if (!floor) {
        s.contact_zc.push_back(magnitude / weight_j);
        contact_sum[p.j] -= f;
      }
    }

    const double vdw = norm(p.vdw_force);
    if (vdw > 0.0) {
      s.contact_zv.push_back(vdw / weight_i);
      vdw_sum[p.i] += p.vdw_force;
      if (!floor) {
        s.contact_zv.push_back(vdw / weight_j);
        vdw_sum[p.j] -= p.vdw_force;
      }
    }
  }

  s.particle_zc.resize(count);
  s.particle_zv.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double weight = particles.mass[i] * gravity;
    s.particle_zc[i] = norm(contact_sum[i]) / weight;
    s.particle_zv[i] = norm(vdw_sum[i]) / weight;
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
  return force_distributions(force_samples(particles, pairs, gravity), options);
}

}  // namespace finepack
