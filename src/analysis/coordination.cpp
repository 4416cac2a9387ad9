#include "analysis/coordination.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "analysis/pair_grid.hpp"

namespace finepack {
namespace {

// Calls f(i, j) once for each pair of neighbours (centres closer than
// contact_factor * (d_i + d_j) / 2).
template <class F>
void for_each_neighbour_pair(const Particles& particles, const Domain& domain,
                             double contact_factor, F f) {
  if (particles.size() < 2) return;
  if (!(contact_factor > 0.0)) {
    throw std::invalid_argument("coordination: contact_factor must be positive");
  }
  // The grid must reach the widest pair threshold, that of two of the
  // largest spheres; each pair is then tested against its own threshold.
  const double r_max = *std::max_element(particles.radius.begin(), particles.radius.end());
  const PairGrid grid(particles.position, domain, contact_factor * 2.0 * r_max);
  const HotArray<double>& radius = particles.radius;
  grid.for_each_pair([&](std::uint32_t i, std::uint32_t j, const Vec3&, double r2) {
    const double reach = contact_factor * (radius[i] + radius[j]);
    if (r2 < reach * reach) f(i, j);
  });
}

// Spheres in `groups` groups (group_of(i)): how many of each, the
// neighbour pairs of each pair of groups, the mean neighbours of group b a
// sphere of group a has.
struct GroupCounts {
  std::vector<std::size_t> count;
  std::vector<std::vector<std::size_t>> pairs;
  std::vector<std::vector<double>> mean_neighbours;
};
template <class GroupOf>
GroupCounts group_counts(const Particles& particles, const Domain& domain, std::size_t groups,
                         GroupOf group_of, double contact_factor) {
  GroupCounts g;
  g.count.assign(groups, 0);
  g.pairs.assign(groups, std::vector<std::size_t>(groups, 0));
  g.mean_neighbours.assign(groups, std::vector<double>(groups, 0.0));
  for (std::size_t i = 0; i < particles.size(); ++i)
    ++g.count[group_of(static_cast<std::uint32_t>(i))];
  for_each_neighbour_pair(particles, domain, contact_factor, [&](std::uint32_t i, std::uint32_t j) {
    const std::size_t a = group_of(i), b = group_of(j);
    ++g.pairs[std::min(a, b)][std::max(a, b)];
    g.mean_neighbours[a][b] += 1.0;
    g.mean_neighbours[b][a] += 1.0;
  });
  for (std::size_t a = 0; a < groups; ++a) {
    for (std::size_t b = a + 1; b < groups; ++b) g.pairs[b][a] = g.pairs[a][b];
    for (std::size_t b = 0; b < groups; ++b)
      g.mean_neighbours[a][b] =
          g.count[a] > 0 ? g.mean_neighbours[a][b] / static_cast<double>(g.count[a]) : 0.0;
  }
  return g;
}

}  // namespace

std::vector<int> coordination_numbers(const Particles& particles, const Domain& domain,
                                      double contact_factor) {
  std::vector<int> numbers(particles.size(), 0);
  for_each_neighbour_pair(particles, domain, contact_factor, [&](std::uint32_t i, std::uint32_t j) {
    ++numbers[i];
    ++numbers[j];
  });
  return numbers;
}

double volume_weighted_coordination(const Particles& particles, const std::vector<int>& numbers) {
  double weighted = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    const double r = particles.radius[i];
    weighted += r * r * r * numbers[i];
    volume += r * r * r;
  }
  return volume > 0.0 ? weighted / volume : 0.0;
}

std::optional<SpeciesCoordination> species_coordination(const Particles& particles,
                                                        const Domain& domain,
                                                        double contact_factor) {
  if (particles.size() == 0) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(particles.radius.begin(), particles.radius.end());
  const double r_small = *lo, r_large = *hi;
  if (r_small == r_large) return std::nullopt;
  for (const double r : particles.radius) {
    if (r != r_small && r != r_large) return std::nullopt;  // more than two sizes
  }
  const GroupCounts g = group_counts(
      particles, domain, 2,
      [&](std::uint32_t i) -> std::size_t { return particles.radius[i] == r_small ? 0 : 1; },
      contact_factor);
  SpeciesCoordination s;
  s.diameter = {2.0 * r_small, 2.0 * r_large};
  s.count = {g.count[0], g.count[1]};
  s.pairs = {g.pairs[0][0], g.pairs[0][1], g.pairs[1][1]};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) s.mean_neighbours[a][b] = g.mean_neighbours[a][b];
  return s;
}

MaterialCoordination material_coordination(const Particles& particles, const Domain& domain,
                                           std::size_t materials, double contact_factor) {
  const GroupCounts g = group_counts(
      particles, domain, materials,
      [&](std::uint32_t i) -> std::size_t { return particles.material[i]; }, contact_factor);
  return {g.count, g.pairs, g.mean_neighbours};
}

double mean_coordination(const std::vector<int>& numbers) {
  if (numbers.empty()) return 0.0;
  double sum = 0.0;
  for (const int z : numbers) sum += z;
  return sum / static_cast<double>(numbers.size());
}

CoordinationHistogram coordination_histogram(const std::vector<int>& numbers) {
  CoordinationHistogram h;
  h.particles = numbers.size();
  const int top = numbers.empty() ? -1 : *std::max_element(numbers.begin(), numbers.end());
  h.count.assign(static_cast<std::size_t>(top + 1), 0);
  for (const int z : numbers) ++h.count[static_cast<std::size_t>(z)];
  return h;
}

}  // namespace finepack
