// Particle size distributions (docs/PHYSICS.md section 7): one plain parameter
// struct per family, gathered in a closed std::variant. All diameters in
// metres.
//
// Sampling is deterministic. For the continuous families the i-th diameter is
// the inverse cumulative distribution of uniform01(seed, kDiameter, i), so it
// depends only on the seed and i: asking for more particles appends to the
// list without changing the ones before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace finepack {

// Every sphere has the same diameter.
struct Monosized {
  double diameter = 0.0;  // m
};

// Two sizes d1 < d2 in the exact number ratio n1 : n2 (docs/PHYSICS.md section 7,
// e.g. 50:100 um at 8:2). The ratio parts may be any positive numbers; only
// their proportion matters.
struct Bimodal {
  double d1 = 0.0;  // m, the small size
  double d2 = 0.0;  // m, the large size
  double n1 = 0.0;  // number-ratio part of d1
  double n2 = 0.0;  // number-ratio part of d2
};

// Normal distribution of the diameter, number basis, truncated to
// [d_min, d_max] (docs/PHYSICS.md section 7: pdf exp(-(d - mean)^2 / (2 S^2)) /
// (sqrt(2 pi) S), renormalised on the range). The range must contain the mean.
struct Gaussian {
  double mean = 0.0;       // m, dbar
  double deviation = 0.0;  // m, S, of the untruncated normal
  double d_min = 0.0;      // m
  double d_max = 0.0;      // m
};

// ln d normal with median exp(mu) and geometric standard deviation
// sigma_g = exp(sigma) > 1, number basis, truncated to [d_min, d_max], which
// must contain the median.
struct Lognormal {
  double median = 0.0;         // m
  double geometric_std = 0.0;  // sigma_g, dimensionless, > 1
  double d_min = 0.0;          // m
  double d_max = 0.0;          // m
};

// What a tabulated cumulative distribution counts: the fraction of the
// particles (Number) or of their volume, i.e. mass (Volume, as sieve and
// laser-diffraction data usually are) below each diameter.
enum class CumulativeBasis { Number, Volume };

// A measured cumulative distribution Q(d), linear between the rows.
// diameters strictly increasing; cumulative nondecreasing from 0 to 1.
struct Tabulated {
  std::vector<double> diameters;   // m
  std::vector<double> cumulative;  // fraction below diameters[k], 0..1
  CumulativeBasis basis = CumulativeBasis::Number;
};

using SizeDistribution = std::variant<Monosized, Bimodal, Gaussian, Lognormal, Tabulated>;

// Throws std::invalid_argument, naming the family and the offending
// parameter, if the parameters do not define a distribution of positive,
// finite diameters.
void validate(const SizeDistribution& dist);

// The support of the distribution: no sample lies outside
// [min_diameter, max_diameter]. The lattice cell is sized from the largest.
double min_diameter(const SizeDistribution& dist);
double max_diameter(const SizeDistribution& dist);

// The number fraction of particles with diameter <= d (the cumulative
// distribution that sample_diameters draws from).
double number_cdf(const SizeDistribution& dist, double d);

// One line for logs and `finepack info`, in micrometres, e.g.
// "gaussian: mean 55 um, deviation 2 um, truncated to [50, 60] um".
std::string describe(const SizeDistribution& dist);

// `count` diameters (m). Validates first.
//   Monosized: all equal.
//   Bimodal: exact counts, count * n1 / (n1 + n2) of d1 and the rest of d2,
//     listed small first (insert_lattice assigns them to sites at random).
//     Throws std::invalid_argument if that count is not a whole number.
//   Gaussian, Lognormal, Tabulated: inverse cumulative distribution of the
//     counter-based uniform of each particle index.
std::vector<double> sample_diameters(const SizeDistribution& dist, std::size_t count,
                                     std::uint64_t seed);

// The exact split of a bimodal count, {n_small, n_large}; throws
// std::invalid_argument with the arithmetic spelled out when it is not whole.
struct BimodalCounts {
  std::size_t small = 0;
  std::size_t large = 0;
};
BimodalCounts bimodal_counts(const Bimodal& b, std::size_t count);

}  // namespace finepack
