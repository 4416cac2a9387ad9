#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace finepack {

void CellGrid::build(std::span<const Vec3> positions, const Domain& domain, double min_cell) {
  const std::size_t n = positions.size();
  double z_lo = 0.0, z_hi = 0.0;
  if (n > 0) {
    z_lo = z_hi = positions[0].z;
    for (const Vec3& p : positions) {
      z_lo = std::min(z_lo, p.z);
      z_hi = std::max(z_hi, p.z);
    }
  }
  nx_ = std::max(1, static_cast<int>(std::floor(domain.lx / min_cell)));
  ny_ = std::max(1, static_cast<int>(std::floor(domain.ly / min_cell)));
  const double layers = std::floor((z_hi - z_lo) / min_cell) + 1.0;
  // A particle shot far above the bed would make the grid huge: refuse it
  // (the health checks normally stop such a run first).
  if (!(layers < 1e6)) {
    throw std::runtime_error(fmt::format("the particles span {:.4g} m in height ({:.3g} neighbour cells); "
                                         "a particle has escaped", z_hi - z_lo, layers));
  }
  nz_ = std::max(1, static_cast<int>(layers));
  hx_ = domain.lx / nx_;
  hy_ = domain.ly / ny_;
  hz_ = min_cell;
  z0_ = z_lo;

  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = positions[i];
    const int cx = std::clamp(static_cast<int>(p.x / hx_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(p.y / hy_), 0, ny_ - 1);
    const int cz = std::clamp(static_cast<int>((p.z - z0_) / hz_), 0, nz_ - 1);
    const auto c = static_cast<std::uint32_t>((static_cast<std::size_t>(cz) * ny_ + cy) * nx_ + cx);
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Counting sort, stable: particles of a cell keep their relative order.
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

void CellGrid::stencil(std::uint32_t c, std::vector<std::uint32_t>& out, bool from_c) const {
  out.clear();
  const int cx = static_cast<int>(c % nx_);
  const int cy = static_cast<int>((c / nx_) % ny_);
  const int cz = static_cast<int>(c / (static_cast<std::size_t>(nx_) * ny_));
  for (int dz = from_c ? 0 : -1; dz <= 1; ++dz) {  // cells below c in z all have lower indices
    const int z = cz + dz;
    if (z < 0 || z >= nz_) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = (cy + dy + ny_) % ny_;
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = (cx + dx + nx_) % nx_;
        const auto cell = static_cast<std::uint32_t>((static_cast<std::size_t>(z) * ny_ + y) * nx_ + x);
        if (!from_c || cell >= c) out.push_back(cell);
      }
    }
  }
  // With fewer than three cells along a periodic axis the block wraps onto
  // itself; each cell must be visited once. (With three or more the 27 are
  // distinct, and sorting them, a fifth of a dilute fall's list build, is
  // not needed: their order does not matter.)
  if (nx_ < 3 || ny_ < 3) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

bool CellGrid::in_particle_order() const {
  for (std::size_t k = 0; k < sorted_.size(); ++k) {
    if (sorted_[k] != k) return false;
  }
  return true;
}

}  // namespace finepack
