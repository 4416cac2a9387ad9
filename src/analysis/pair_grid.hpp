// A cell grid over particle centres for the pair searches of the analysis
// (coordination, RDF; docs/PHYSICS.md section 8). Periodic in x and y, open in z,
// as the packing box is (docs/PHYSICS.md section 7). Cells are at least `cutoff`
// wide, so every pair closer than the cutoff lies in the same or in adjacent
// cells: building is O(N) and a search visits O(N) pairs at fixed density.
//
// The analysis keeps its own grid rather than the engine's neighbour list so
// that it runs on any Particles (a loaded snapshot, a test lattice) and with
// cutoffs (the RDF's r_max) far longer than the contact range.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"

namespace finepack {

class PairGrid {
 public:
  // Bins `positions`, which must outlive the grid. Throws std::invalid_argument
  // when cutoff is not positive or exceeds half the periodic box (only the
  // nearest image of a pair is seen) or when a position is not finite.
  PairGrid(std::span<const Vec3> positions, const Domain& domain, double cutoff);

  // Calls visit(i, j, d, r2) once for every unordered pair i < j whose
  // minimum-image centre distance is below the cutoff; d = x_j - x_i
  // (minimum image) and r2 = |d|^2.
  template <class Visit>
  void for_each_pair(Visit&& visit) const;

  [[nodiscard]] int cells_x() const { return nx_; }
  [[nodiscard]] int cells_y() const { return ny_; }
  [[nodiscard]] int cells_z() const { return nz_; }

 private:
  [[nodiscard]] std::size_t cell_index(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * static_cast<std::size_t>(ny_) +
            static_cast<std::size_t>(cy)) *
               static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(cx);
  }

  std::span<const Vec3> positions_;
  Domain domain_;
  double cutoff2_ = 0.0;
  int nx_ = 1;
  int ny_ = 1;
  int nz_ = 1;
  // Counting sort of the slots by cell: the slots of cell c are
  // sorted_[start_[c] .. start_[c + 1]).
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> sorted_;
};

template <class Visit>
void PairGrid::for_each_pair(Visit&& visit) const {
  const std::span<const Vec3> x = positions_;
  // With fewer than three cells along a periodic axis the offsets -1 and +1
  // would reach the same cell twice; the constructor then uses a single cell,
  // whose only offset is 0.
  const int reach_x = nx_ >= 3 ? 1 : 0;
  const int reach_y = ny_ >= 3 ? 1 : 0;
  for (int cz = 0; cz < nz_; ++cz) {
    for (int cy = 0; cy < ny_; ++cy) {
      for (int cx = 0; cx < nx_; ++cx) {
        const std::size_t c = cell_index(cx, cy, cz);
        for (int oz = -1; oz <= 1; ++oz) {
          const int nz = cz + oz;
          if (nz < 0 || nz >= nz_) continue;  // z is open: no wrap
          for (int oy = -reach_y; oy <= reach_y; ++oy) {
            const int ny = (cy + oy + ny_) % ny_;
            for (int ox = -reach_x; ox <= reach_x; ++ox) {
              const int nx = (cx + ox + nx_) % nx_;
              const std::size_t n = cell_index(nx, ny, nz);
              for (std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
                const std::uint32_t i = sorted_[a];
                for (std::uint32_t b = start_[n]; b < start_[n + 1]; ++b) {
                  const std::uint32_t j = sorted_[b];
                  if (j <= i) continue;  // each unordered pair once
                  const Vec3 d = domain_.minimum_image(x[j] - x[i]);
                  const double r2 = norm2(d);
                  if (r2 < cutoff2_) visit(i, j, d, r2);
                }
              }
            }
          }
        }
      }
    }
  }
}

}  // namespace finepack
