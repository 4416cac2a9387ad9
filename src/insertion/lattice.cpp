#include "insertion/lattice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/random.hpp"
#include "insertion/random_streams.hpp"

namespace finepack {
namespace {

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

// The order in which the sites take the list's entries: our own
// Fisher-Yates rather than std::shuffle, whose algorithm is not specified
// and differs between standard libraries.
std::vector<std::size_t> shuffled_order(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  CounterRng rng(seed, random_stream::kSiteShuffle);
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = rng.below(i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

// Uniform in [-1, 1) from the counter of one site and axis.
double symmetric_unit(std::uint64_t seed, std::uint64_t stream, std::size_t site, int axis) {
  return 2.0 * uniform01(seed, stream, 3 * site + static_cast<std::size_t>(axis)) - 1.0;
}

}  // namespace

void validate(const LatticeSpec& s) {
  if (s.nx <= 0 || s.ny <= 0 || s.nz <= 0) {
    fail(fmt::format("lattice: nx, ny, nz must be positive (got {} x {} x {})", s.nx, s.ny, s.nz));
  }
  if (!std::isfinite(s.cell_factor) || s.cell_factor <= 1.0) {
    fail(fmt::format("lattice: cell_factor must be above 1 so that neighbours start apart (got {})",
                     s.cell_factor));
  }
  if (!std::isfinite(s.velocity_jitter) || s.velocity_jitter < 0.0) {
    fail(fmt::format("lattice: velocity_jitter must be a finite speed >= 0 m/s (got {})",
                     s.velocity_jitter));
  }
  if (!std::isfinite(s.position_jitter) || s.position_jitter < 0.0 || s.position_jitter > 1.0) {
    fail(
        fmt::format("lattice: position_jitter is a fraction of the free gap and must lie in [0, 1] "
                    "(got {})",
                    s.position_jitter));
  }
  if (!std::isfinite(s.z_offset) || s.z_offset < 0.0) {
    fail(fmt::format("lattice: z_offset must be a finite gap >= 0 m (got {})", s.z_offset));
  }
}

std::size_t site_count(const LatticeSpec& s) {
  return static_cast<std::size_t>(s.nx) * static_cast<std::size_t>(s.ny) *
         static_cast<std::size_t>(s.nz);
}

InsertionResult insert_lattice(const LatticeSpec& spec, const std::vector<double>& diameters,
                               double density) {
  return insert_lattice(spec, diameters, std::vector<std::uint16_t>(diameters.size(), 0),
                        {density});
}

InsertionResult insert_lattice(const LatticeSpec& spec, const std::vector<double>& diameters,
                               const std::vector<std::uint16_t>& materials,
                               const std::vector<double>& densities) {
  validate(spec);
  const std::size_t n = site_count(spec);
  if (diameters.size() != n) {
    fail(
        fmt::format("lattice: {} x {} x {} = {} sites but {} diameters; the particle count must "
                    "equal nx*ny*nz",
                    spec.nx, spec.ny, spec.nz, n, diameters.size()));
  }
  if (materials.size() != n) fail("lattice: one material per diameter");
  for (const double density : densities) {
    if (!std::isfinite(density) || density <= 0.0) {
      fail(fmt::format("lattice: density must be positive and finite (got {} kg/m^3)", density));
    }
  }
  for (const std::uint16_t m : materials) {
    if (m >= densities.size()) fail(fmt::format("lattice: material {} has no density", m));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(diameters[i]) || diameters[i] <= 0.0) {
      fail(fmt::format("lattice: diameter {} is not a positive, finite length (got {} m)", i,
                       diameters[i]));
    }
  }

  const std::vector<std::size_t> order = shuffled_order(n, spec.seed);

  InsertionResult result;
  const double a = spec.cell_factor * *std::max_element(diameters.begin(), diameters.end());
  result.cell_length = a;
  result.domain.lx = spec.nx * a;
  result.domain.ly = spec.ny * a;
  result.domain.floor = true;

  const double j = spec.velocity_jitter;
  std::size_t site = 0;
  for (int k = 0; k < spec.nz; ++k) {
    for (int jy = 0; jy < spec.ny; ++jy) {
      for (int ix = 0; ix < spec.nx; ++ix, ++site) {
        const double d = diameters[order[site]];
        const std::uint16_t material = materials[order[site]];
        // The sphere may move by less than its free gap, so it stays inside
        // its own cell: no overlap with neighbours, the floor, or images.
        const double reach = spec.position_jitter * 0.5 * (a - d);
        const auto offset = [&](int axis) {
          return reach == 0.0 ? 0.0
                              : reach * symmetric_unit(spec.seed, random_stream::kPositionJitter,
                                                       site, axis);
        };
        const Vec3 x = {(ix + 0.5) * a + offset(0), (jy + 0.5) * a + offset(1),
                        (k + 0.5) * a + spec.z_offset + offset(2)};
        const auto jitter = [&](int axis) {
          return j == 0.0
                     ? 0.0
                     : j * symmetric_unit(spec.seed, random_stream::kVelocityJitter, site, axis);
        };
        const Vec3 v = {jitter(0), jitter(1), jitter(2)};
        result.particles.add(0.5 * d, densities[material], x, v, {}, -1, material);
      }
    }
  }
  return result;
}

}  // namespace finepack
