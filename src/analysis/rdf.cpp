#include "analysis/rdf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "analysis/pair_grid.hpp"

namespace finepack {

double rdf_length_unit(const Particles& particles) {
  if (particles.size() == 0) throw std::invalid_argument("rdf_length_unit: no particles");
  const auto [lo, hi] = std::minmax_element(particles.radius.begin(), particles.radius.end());
  const bool monosized = *hi - *lo <= 1e-12 * *hi;
  return monosized ? 2.0 * *lo : *lo;
}

Rdf radial_distribution(const Particles& particles, const Domain& domain, double length_unit,
                        double r_max_units, double bin_width_units) {
  if (!(length_unit > 0.0) || !(r_max_units > 0.0) || !(bin_width_units > 0.0)) {
    throw std::invalid_argument(
        "radial_distribution: length unit, r_max and bin width must be positive");
  }
  Rdf out;
  out.length_unit = length_unit;
  out.bin_width = bin_width_units * length_unit;
  // Checked before anything else, so that a bad request fails the same way
  // on a degenerate packing. Beyond half the box a shell would meet its own
  // periodic images, which the minimum-image search does not count.
  const double half_box = 0.5 * std::min(domain.lx, domain.ly);
  const double requested = r_max_units * length_unit;
  if (requested > half_box) {
    throw std::invalid_argument("radial_distribution: r_max = " + std::to_string(requested) +
                                " m exceeds half the periodic box (" + std::to_string(half_box) +
                                " m); lower r_max");
  }
  // Whole bins, rounded up (the tolerance keeps r_max = 3, width 0.01 at 300
  // bins) unless that would cross half the box.
  auto bins =
      static_cast<std::size_t>(std::max(1.0, std::ceil(r_max_units / bin_width_units - 1e-9)));
  if (static_cast<double>(bins) * out.bin_width > half_box) --bins;
  if (bins == 0) {
    throw std::invalid_argument("radial_distribution: the bin width exceeds half the box");
  }
  const double r_max = static_cast<double>(bins) * out.bin_width;

  out.r.resize(bins);
  out.r_over_unit.resize(bins);
  out.pairs.assign(bins, 0);
  out.g.assign(bins, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < bins; ++k) {
    out.r[k] = (static_cast<double>(k) + 0.5) * out.bin_width;
    out.r_over_unit[k] = out.r[k] / length_unit;
  }

  const std::size_t count = particles.size();
  if (count < 2) return out;
  const auto [zlo, zhi] =
      std::minmax_element(particles.position.begin(), particles.position.end(),
                          [](const Vec3& a, const Vec3& b) { return a.z < b.z; });
  out.zc_min = zlo->z;
  out.zc_max = zhi->z;
  const double height = out.zc_max - out.zc_min;
  if (!(height > 0.0)) return out;  // one layer: no volume density to normalise by
  out.valid = true;
  out.rho_n = static_cast<double>(count) / (domain.area() * height);

  const PairGrid grid(particles.position, domain, r_max);
  const double inverse_width = 1.0 / out.bin_width;
  grid.for_each_pair([&](std::uint32_t, std::uint32_t, const Vec3&, double r2) {
    const auto k = static_cast<std::size_t>(std::sqrt(r2) * inverse_width);
    if (k < bins) out.pairs[k] += 2;  // both orders, as the sum over reference particles
  });

  for (std::size_t k = 0; k < bins; ++k) {
    const double r = out.r[k];
    double inside = 0.0;  // sum_i f_i(r)
    for (std::size_t i = 0; i < count; ++i) {
      const double z0 = particles.position[i].z;
      const double zone = std::min(z0 + r, out.zc_max) - std::max(z0 - r, out.zc_min);
      inside += std::clamp(zone / (2.0 * r), 0.0, 1.0);
    }
    const double r_lo = static_cast<double>(k) * out.bin_width;
    const double r_hi = r_lo + out.bin_width;
    const double shell = 4.0 / 3.0 * std::numbers::pi * (r_hi * r_hi * r_hi - r_lo * r_lo * r_lo);
    out.g[k] = static_cast<double>(out.pairs[k]) / (out.rho_n * shell * inside);
  }
  return out;
}

}  // namespace finepack
