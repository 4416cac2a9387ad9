#include "analysis/porosity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "analysis/sphere_slab.hpp"

namespace finepack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The mean of the columns' tops (see porosity.hpp); columns of about
// `width` in each periodic direction, at least one (a box of exactly k
// widths, to rounding, has k).
double surface_height(const Particles& particles, const Domain& domain, double base, double width) {
  const auto nx =
      static_cast<std::size_t>(std::max(1.0, std::floor(domain.lx / width * (1.0 + 1e-12))));
  const auto ny =
      static_cast<std::size_t>(std::max(1.0, std::floor(domain.ly / width * (1.0 + 1e-12))));
  std::vector<double> top(nx * ny, base);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    // Positions lie in the box; the min guards the rounding at its far side.
    const std::size_t cx =
        std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, x.x / domain.lx * nx)));
    const std::size_t cy =
        std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, x.y / domain.ly * ny)));
    double& t = top[cy * nx + cx];
    t = std::max(t, x.z + particles.radius[i]);
  }
  double sum = 0.0;
  for (const double t : top) sum += t;
  return sum / static_cast<double>(top.size());
}

}  // namespace

double slab_porosity(const Particles& particles, const Domain& domain, double z_lo, double z_hi) {
  if (!(z_hi > z_lo)) return kNaN;
  double solid = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    solid += sphere_slab_volume(particles.radius[i], particles.position[i].z, z_lo, z_hi);
  }
  return 1.0 - solid / (domain.area() * (z_hi - z_lo));
}

std::vector<double> slab_solid_fractions(const Particles& particles, const Domain& domain,
                                         double z_lo, double z_hi, std::size_t materials) {
  std::vector<double> solid(materials, 0.0);
  if (!(z_hi > z_lo)) return std::vector<double>(materials, kNaN);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    solid[particles.material[i]] +=
        sphere_slab_volume(particles.radius[i], particles.position[i].z, z_lo, z_hi);
  }
  for (double& v : solid) v /= domain.area() * (z_hi - z_lo);
  return solid;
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
  double smallest_radius = std::numeric_limits<double>::infinity();
  p.h_top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const double r = particles.radius[i];
    const double z = particles.position[i].z;
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    diameter_sum += 2.0 * r;
    p.h_top = std::max(p.h_top, z + r);
    lowest_bottom = std::min(lowest_bottom, z - r);
    smallest_radius = std::min(smallest_radius, r);
  }
  // The paper's box stands on the floor; without one it starts at the lowest
  // particle bottom.
  p.base = domain.floor ? 0.0 : lowest_bottom;
  p.box = 1.0 - solid / (domain.area() * (p.h_top - p.base));

  const double margin = margin_diameters * diameter_sum / static_cast<double>(count);
  p.slab_lo = p.base + margin;
  p.slab_hi = p.h_top - margin;
  // A slab thinner than a mean diameter samples a few planes of the bed,
  // not a volume of it (a lattice's gives anything from its densest plane
  // to its emptiest): none then, as for a bed too thin for the margins.
  p.bulk_valid = p.slab_hi - p.slab_lo >= diameter_sum / static_cast<double>(count);
  p.bulk = p.bulk_valid ? slab_porosity(particles, domain, p.slab_lo, p.slab_hi) : kNaN;

  const double mean_diameter = diameter_sum / static_cast<double>(count);
  p.h_surface = surface_height(particles, domain, p.base, mean_diameter);
  p.below_surface = slab_porosity(particles, domain, p.base, p.h_surface);
  p.depth = (p.h_surface - p.base) / (2.0 * smallest_radius);
  return p;
}

}  // namespace finepack
