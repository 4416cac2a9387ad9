// Uniform cell grid over the periodic box (x, y) and the occupied height (z),
// used to build Verlet lists in O(N). Cells are at least `min_cell` wide, so
// every partner within that range lies in the 27 cells around a particle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"

namespace finepack {

class CellGrid {
 public:
  // Bins the positions; z extent is taken from the positions themselves.
  void build(std::span<const Vec3> positions, const Domain& domain, double min_cell);

  [[nodiscard]] std::uint32_t cell_of(std::size_t particle) const { return cell_of_[particle]; }
  [[nodiscard]] std::size_t cell_count() const { return cell_start_.size() - 1; }
  // Particles of cell c, in increasing particle order.
  [[nodiscard]] const std::uint32_t* begin(std::uint32_t c) const { return &sorted_[cell_start_[c]]; }
  [[nodiscard]] const std::uint32_t* end(std::uint32_t c) const { return &sorted_[cell_start_[c + 1]]; }
  // The distinct cells of the 3x3x3 block around cell c (periodic in x, y),
  // in no particular order; with from_c only those with index >= c.
  void stencil(std::uint32_t c, std::vector<std::uint32_t>& out, bool from_c = false) const;
  // Whether particle indices already follow the cells (cell_order() is the
  // identity, as after a sorting rebuild): then a cell's particles all come
  // after those of every lower cell.
  [[nodiscard]] bool in_particle_order() const;
  // Particle indices ordered by cell (stable): a locality-preserving order.
  [[nodiscard]] const std::vector<std::uint32_t>& cell_order() const { return sorted_; }

 private:
  int nx_ = 1, ny_ = 1, nz_ = 1;
  double z0_ = 0.0, hx_ = 1.0, hy_ = 1.0, hz_ = 1.0;
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> sorted_;
};

}  // namespace finepack
