// Coordination number of a packing (docs/PHYSICS.md section 8): for each particle,
// the number of other particles whose centre lies closer than
// contact_factor * (d_i + d_j) / 2, with contact_factor = 1.01 in the paper.
// The small allowance counts near-contacts that cohesion holds at a gap. The
// floor is a boundary, not a neighbour, and is never counted.
#pragma once

#include <cstddef>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

inline constexpr double kCoordinationFactor = 1.01;  // docs/PHYSICS.md section 8

// Neighbour count per storage slot. O(N) through a cell grid; polydisperse
// sizes use each pair's own threshold.
[[nodiscard]] std::vector<int> coordination_numbers(const Particles& particles,
                                                    const Domain& domain,
                                                    double contact_factor = kCoordinationFactor);

// The packing's value: the mean over all particles (0 for an empty packing).
[[nodiscard]] double mean_coordination(const std::vector<int>& numbers);

// Distribution of the coordination number: count[k] particles have exactly k
// neighbours, k = 0 .. max.
struct CoordinationHistogram {
  std::vector<std::size_t> count;
  std::size_t particles = 0;

  // Share of the particles with k neighbours (0 beyond the largest k).
  [[nodiscard]] double fraction(std::size_t k) const {
    return k < count.size() && particles > 0
               ? static_cast<double>(count[k]) / static_cast<double>(particles)
               : 0.0;
  }
};

[[nodiscard]] CoordinationHistogram coordination_histogram(const std::vector<int>& numbers);

}  // namespace finepack
