#include "analysis/porosity.hpp"

#include <algorithm>
#include <limits>
#include <numbers>

#include "analysis/sphere_slab.hpp"

namespace finepack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double slab_porosity(const Particles& particles, const Domain& domain, double z_lo, double z_hi) {
  if (!(z_hi > z_lo)) return kNaN;
  double solid = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    solid += sphere_slab_volume(particles.radius[i], particles.position[i].z, z_lo, z_hi);
  }
  return 1.0 - solid / (domain.area() * (z_hi - z_lo));
}

Porosity porosity(const Particles& particles, const Domain& domain, double margin_diameters) {
  Porosity p;
  const std::size_t count = particles.size();
  if (count == 0) {
    p.box = p.bulk = kNaN;
    return p;
  }

  double solid = 0.0;
  double diameter_sum = 0.0;
  double lowest_bottom = std::numeric_limits<double>::infinity();
  p.h_top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const double r = particles.radius[i];
    const double z = particles.position[i].z;
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    diameter_sum += 2.0 * r;
    p.h_top = std::max(p.h_top, z + r);
    lowest_bottom = std::min(lowest_bottom, z - r);
  }
  // The paper's box stands on the floor; without one it starts at the lowest
  // particle bottom.
  p.base = domain.floor ? 0.0 : lowest_bottom;
  p.box = 1.0 - solid / (domain.area() * (p.h_top - p.base));

  const double margin = margin_diameters * diameter_sum / static_cast<double>(count);
  p.slab_lo = p.base + margin;
  p.slab_hi = p.h_top - margin;
  p.bulk_valid = p.slab_hi > p.slab_lo;
  p.bulk = p.bulk_valid ? slab_porosity(particles, domain, p.slab_lo, p.slab_hi) : kNaN;
  return p;
}

}  // namespace finepack
