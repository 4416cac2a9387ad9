// One thread's mesh contacts with the spheres of its run (engine/
// mesh_terms.hpp), kept from the pair phase, which needs them for the
// step's largest overlap, to the closing pass, which turns them into
// forces: one search per sphere and mesh per step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundary/wall.hpp"

namespace finepack {

// Per row and wall after the floor, how many contacts and where they
// begin in `points`.
struct MeshHits {
  std::size_t begin = 0, walls = 0;  // the run's first row; the walls after the floor
  std::vector<std::uint32_t> first;
  std::vector<std::uint8_t> count;
  std::vector<WallPoint> points;
  void reset(std::size_t run_begin, std::size_t rows, std::size_t wall_count) {
    begin = run_begin, walls = wall_count;
    first.resize(rows * walls);
    count.assign(rows * walls, 0);
    points.clear();
  }
  // Wall w (from 1)'s contacts with row j.
  void put(std::size_t j, std::size_t w, const WallPoint* at, std::size_t n) {
    const std::size_t k = (j - begin) * walls + (w - 1);
    first[k] = static_cast<std::uint32_t>(points.size());
    count[k] = static_cast<std::uint8_t>(n);
    points.insert(points.end(), at, at + n);
  }
  [[nodiscard]] std::size_t of(std::size_t j, std::size_t w, const WallPoint*& at) const {
    const std::size_t k = (j - begin) * walls + (w - 1);
    at = points.data() + (count[k] > 0 ? first[k] : 0);
    return count[k];
  }
};

}  // namespace finepack
