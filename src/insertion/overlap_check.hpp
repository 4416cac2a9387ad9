// Finds spheres that overlap each other or the floor, for checking an initial
// state read from a file (a DEM run started from overlaps explodes: the Hertz
// force of docs/PHYSICS.md section 2 at a large overlap is huge).
//
// Cost O(N log N): spheres are binned into cells no smaller than the largest
// diameter, the bins sorted, and only spheres of neighbouring cells compared.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"

namespace finepack {

struct OverlapPair {
  std::size_t i = 0;     // index of one sphere (i < j)
  std::size_t j = 0;     // index of the other
  double overlap = 0.0;  // m, R_i + R_j - distance (minimum image)
};

// The overlapping pair with the smallest j, then the smallest i, if any.
// Pairs count when their overlap exceeds tolerance * (R_i + R_j); tolerance
// 0 flags any overlap, a small positive one accepts the tiny overlaps of a
// settled packing. Positions may lie outside the periodic box.
std::optional<OverlapPair> find_overlap(std::span<const Vec3> position,
                                        std::span<const double> radius, const Domain& domain,
                                        double tolerance = 0.0);

// The first sphere reaching below the floor by more than tolerance * R, if
// the domain has a floor.
std::optional<std::size_t> find_floor_penetration(std::span<const Vec3> position,
                                                  std::span<const double> radius,
                                                  const Domain& domain, double tolerance = 0.0);

}  // namespace finepack
