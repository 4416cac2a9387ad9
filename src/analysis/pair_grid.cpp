#include "analysis/pair_grid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace finepack {
namespace {

// Number of cells of side >= cutoff along a periodic length; 1 when fewer
// than three fit (see for_each_pair).
int periodic_cells(double length, double cutoff) {
  const double n = std::floor(length / cutoff);
  return n >= 3.0 ? static_cast<int>(std::min(n, 1.0e6)) : 1;
}

// Cell of coordinate u in [0, n) along an axis that starts at `lo` and has
// cells of width h; clamped so that rounding at the ends stays inside.
int cell_of(double u, double lo, double h, int n) {
  const double c = std::floor((u - lo) / h);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
}

}  // namespace

PairGrid::PairGrid(std::span<const Vec3> positions, const Domain& domain, double cutoff)
    : positions_(positions), domain_(domain) {
  if (!(cutoff > 0.0)) throw std::invalid_argument("PairGrid: the cutoff must be positive");
  if (cutoff > 0.5 * std::min(domain.lx, domain.ly)) {
    throw std::invalid_argument("PairGrid: cutoff " + std::to_string(cutoff) +
                                " m exceeds half the periodic box; use a larger box or a "
                                "shorter range (only the nearest periodic image is counted)");
  }
  cutoff2_ = cutoff * cutoff;
  const std::size_t count = positions.size();

  double zmin = 0.0;
  double zmax = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument("PairGrid: particle slot " + std::to_string(i) +
                                  " has a non-finite position");
    }
    zmin = i == 0 ? p.z : std::min(zmin, p.z);
    zmax = i == 0 ? p.z : std::max(zmax, p.z);
  }

  nx_ = periodic_cells(domain.lx, cutoff);
  ny_ = periodic_cells(domain.ly, cutoff);
  // z is open: cells span the occupied range. Stray particles far above the
  // packing would make that range, and the cell count, huge; capping the count
  // near 2N only widens cells, which keeps the search correct.
  const std::size_t plane = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  const double nz_fit = std::floor((zmax - zmin) / cutoff);
  const double nz_cap = std::max(1.0, static_cast<double>((2 * count + 27) / plane));
  nz_ = static_cast<int>(std::clamp(nz_fit, 1.0, nz_cap));

  const double hx = domain.lx / nx_;
  const double hy = domain.ly / ny_;
  const double hz = zmax > zmin ? (zmax - zmin) / nz_ : 1.0;
  const std::size_t cells = plane * static_cast<std::size_t>(nz_);

  std::vector<std::uint32_t> cell(count);
  start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    Vec3 p = positions[i];
    domain.wrap(p);
    const int cx = cell_of(p.x, 0.0, hx, nx_);
    const int cy = cell_of(p.y, 0.0, hy, ny_);
    const int cz = cell_of(p.z, zmin, hz, nz_);
    cell[i] = static_cast<std::uint32_t>(cell_index(cx, cy, cz));
    ++start_[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(count);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < count; ++i) sorted_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace finepack
