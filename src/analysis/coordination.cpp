#include "analysis/coordination.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/pair_grid.hpp"

namespace finepack {

std::vector<int> coordination_numbers(const Particles& particles, const Domain& domain,
                                      double contact_factor) {
  std::vector<int> numbers(particles.size(), 0);
  if (particles.size() < 2) return numbers;
  if (!(contact_factor > 0.0)) {
    throw std::invalid_argument("coordination_numbers: contact_factor must be positive");
  }

  // The grid must reach the widest pair threshold, that of two of the
  // largest spheres; each pair is then tested against its own threshold.
  const double r_max = *std::max_element(particles.radius.begin(), particles.radius.end());
  const PairGrid grid(particles.position, domain, contact_factor * 2.0 * r_max);
  const HotArray<double>& radius = particles.radius;
  grid.for_each_pair([&](std::uint32_t i, std::uint32_t j, const Vec3&, double r2) {
    const double reach = contact_factor * (radius[i] + radius[j]);
    if (r2 < reach * reach) {
      ++numbers[i];
      ++numbers[j];
    }
  });
  return numbers;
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
