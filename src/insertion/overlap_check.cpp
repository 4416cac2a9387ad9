#include "insertion/overlap_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace finepack {
namespace {

// A sphere's cell (layer, row, column) packed into one key, most
// significant first, so that sorting by key sorts by cell: 16 B a sphere
// for the sorted table, the check's only memory (a list of 10^7 spheres
// is checked on every process of a run over several).
constexpr int kSideBits = 21;
constexpr std::int64_t kSideCells = std::int64_t{1} << kSideBits;
constexpr std::int64_t kLayers = std::int64_t{1} << (64 - 2 * kSideBits);

std::uint64_t cell_key(std::int64_t iz, std::int64_t iy, std::int64_t ix) {
  return (static_cast<std::uint64_t>(iz) << (2 * kSideBits)) |
         (static_cast<std::uint64_t>(iy) << kSideBits) | static_cast<std::uint64_t>(ix);
}

struct Binned {
  std::uint64_t key;
  std::uint32_t index;
};

// Cells per periodic side: as many as fit with width >= `reach`, at least 1
// and at most kSideCells (wider cells find the same pairs, more slowly).
std::int64_t cells_along(double length, double reach) {
  const double fit = std::floor(length / reach);
  return fit < 1.0                                ? 1
         : fit >= static_cast<double>(kSideCells) ? kSideCells
                                                  : static_cast<std::int64_t>(fit);
}

// Distinct neighbour indices of cell c among n periodic cells (fewer than 3
// when n < 3, so no pair is visited twice through one cell).
std::vector<std::int64_t> periodic_neighbours(std::int64_t c, std::int64_t n) {
  std::vector<std::int64_t> out;
  for (std::int64_t d = -1; d <= 1; ++d) {
    const std::int64_t m = ((c + d) % n + n) % n;
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

}  // namespace

std::optional<OverlapPair> find_overlap(std::span<const Vec3> position,
                                        std::span<const double> radius, const Domain& domain,
                                        double tolerance) {
  if (position.size() != radius.size()) throw std::invalid_argument("find_overlap: size mismatch");
  if (!(domain.lx > 0.0) || !(domain.ly > 0.0)) {
    throw std::invalid_argument("find_overlap: the domain needs positive lx and ly");
  }
  const std::size_t n = position.size();
  if (n < 2) return std::nullopt;
  if (n > UINT32_MAX) throw std::invalid_argument("find_overlap: more spheres than 32-bit indices");

  // Two spheres can only touch when their centres are closer than twice the
  // largest radius: that is the cell width.
  const double reach = 2.0 * *std::max_element(radius.begin(), radius.end());
  const std::int64_t ncx = cells_along(domain.lx, reach);
  const std::int64_t ncy = cells_along(domain.ly, reach);
  const double wx = domain.lx / static_cast<double>(ncx);
  const double wy = domain.ly / static_cast<double>(ncy);
  double z0 = position[0].z;
  for (const Vec3& p : position) z0 = std::min(z0, p.z);
  struct Cell {
    std::int64_t iz, iy, ix;
  };
  const auto cell_of = [&](std::size_t i) {
    Vec3 p = position[i];
    domain.wrap(p);
    // Clamped so that an absurd height (found by fuzzing: z = 2e45) cannot
    // overflow the key; far-apart spheres in one clamped layer are still
    // told apart by their distance.
    const double layer = std::min(std::floor((p.z - z0) / reach), static_cast<double>(kLayers - 1));
    return Cell{static_cast<std::int64_t>(layer),
                std::min(ncy - 1, static_cast<std::int64_t>(p.y / wy)),
                std::min(ncx - 1, static_cast<std::int64_t>(p.x / wx))};
  };
  std::vector<Binned> sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Cell c = cell_of(i);
    sorted[i] = {cell_key(c.iz, c.iy, c.ix), static_cast<std::uint32_t>(i)};
  }
  std::sort(sorted.begin(), sorted.end(), [](const Binned& a, const Binned& b) {
    return a.key != b.key ? a.key < b.key : a.index < b.index;
  });
  const auto by_cell = [](const Binned& a, const Binned& b) { return a.key < b.key; };
  std::optional<OverlapPair> best;
  for (std::size_t j = 0; j < n; ++j) {
    const Cell cj = cell_of(j);
    for (std::int64_t iz = cj.iz - 1; iz <= cj.iz + 1; ++iz) {
      if (iz < 0 || iz >= kLayers) continue;
      for (std::int64_t iy : periodic_neighbours(cj.iy, ncy)) {
        for (std::int64_t ix : periodic_neighbours(cj.ix, ncx)) {
          const Binned probe{cell_key(iz, iy, ix), 0};
          const auto [lo, hi] = std::equal_range(sorted.begin(), sorted.end(), probe, by_cell);
          for (auto it = lo; it != hi; ++it) {
            const std::size_t i = it->index;
            if (i >= j) continue;
            const double sum = radius[i] + radius[j];
            const double limit = (1.0 - tolerance) * sum;
            const Vec3 d = domain.minimum_image(position[j] - position[i]);
            const double r2 = norm2(d);
            if (r2 < limit * limit && (!best || i < best->i)) {
              best = OverlapPair{i, j, sum - std::sqrt(r2)};
            }
          }
        }
      }
    }
    if (best) return best;  // the smallest j has been found
  }
  return std::nullopt;
}

std::optional<std::size_t> find_floor_penetration(std::span<const Vec3> position,
                                                  std::span<const double> radius,
                                                  const Domain& domain, double tolerance) {
  if (!domain.floor) return std::nullopt;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (radius[i] - position[i].z > tolerance * radius[i]) return i;
  }
  return std::nullopt;
}

}  // namespace finepack
