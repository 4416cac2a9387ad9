// Coordination number of a packing (docs/PHYSICS.md section 8): for each particle,
// the number of other particles whose centre lies closer than
// contact_factor * (d_i + d_j) / 2, with contact_factor = 1.01 in the paper.
// The small allowance counts near-contacts that cohesion holds at a gap. The
// floor is a boundary, not a neighbour, and is never counted.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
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

// The mean weighted by each sphere's volume: in a bed of two sizes, the
// coordination that a unit of the powder's mass sees.
[[nodiscard]] double volume_weighted_coordination(const Particles& particles,
                                                  const std::vector<int>& numbers);

// A bed of exactly two sizes, by species (0: the small spheres, 1: the
// large): how many of each, and how many neighbours of each kind a sphere
// of each kind has on average. The coordination of species a is
// mean_neighbours[a][0] + mean_neighbours[a][1].
struct SpeciesCoordination {
  std::array<double, 2> diameter{};    // m
  std::array<std::size_t, 2> count{};  // spheres
  std::array<std::size_t, 3> pairs{};  // neighbour pairs small-small, small-large, large-large
  std::array<std::array<double, 2>, 2> mean_neighbours{};  // [of species a][of species b]
};

// Empty unless the bed holds exactly two sizes.
[[nodiscard]] std::optional<SpeciesCoordination> species_coordination(
    const Particles& particles, const Domain& domain, double contact_factor = kCoordinationFactor);

// The same by material (Particles::material, `materials` of them): how many
// spheres of each, the neighbour pairs of each pair of materials
// (pairs[a][b] = pairs[b][a]) and the mean neighbours of material b that a
// sphere of material a has.
struct MaterialCoordination {
  std::vector<std::size_t> count;
  std::vector<std::vector<std::size_t>> pairs;
  std::vector<std::vector<double>> mean_neighbours;  // [of material a][of material b]
};
[[nodiscard]] MaterialCoordination material_coordination(
    const Particles& particles, const Domain& domain, std::size_t materials,
    double contact_factor = kCoordinationFactor);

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
