// Probability-density histograms of dimensionless samples, for the force
// distributions P(z_c) and P(z_v) (docs/PHYSICS.md section 8).
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <vector>

namespace finepack {

struct DensityHistogram {
  double z_max = 0.0;  // upper end of the binned range [0, z_max]
  double bin_width = 0.0;
  std::vector<double> centre;
  // Samples per unit z over the total sample count, so that the density is
  // the true P(z) even where a tail beyond z_max is cut off the plot:
  // integral() + outside_range / samples = 1.
  std::vector<double> density;
  std::size_t samples = 0;
  std::size_t outside_range = 0;  // samples > z_max (or < 0), counted in no bin
  double mean = std::numeric_limits<double>::quiet_NaN();  // over all samples
  double max = std::numeric_limits<double>::quiet_NaN();

  // Sum of density * bin_width: 1 when every sample lies in [0, z_max].
  [[nodiscard]] double integral() const;
};

// Value at quantile q in [0, 1], nearest-rank definition (the smallest sample
// with at least q of them at or below it). O(n) on a copy. NaN when empty.
[[nodiscard]] double quantile(std::vector<double> values, double q);

// Smallest number of the form {1, 2, 5} x 10^k at or above x (x > 0), so that
// automatic plot ranges are round; 0 for x <= 0.
[[nodiscard]] double round_up_125(double x);

inline constexpr double kAutoRangeQuantile = 0.999;

// Histogram of `samples` on `bins` equal bins over [0, z_max]; the last bin is
// closed, so z = z_max is counted. Without z_max: the 99.9th percentile
// rounded up by round_up_125 (1 when all samples are 0). Throws
// std::invalid_argument for bins == 0 or a non-positive z_max.
[[nodiscard]] DensityHistogram density_histogram(const std::vector<double>& samples,
                                                 std::size_t bins,
                                                 std::optional<double> z_max = std::nullopt);

// The same histogram from two passes over a stream of samples, holding none
// of them: survey() sees every sample once, then bin() sees the same
// samples again in the same order. The automatic range needs no sample
// table: round_up_125 is monotone, so the rounded quantile is the rounded
// value of the sample at that rank, and the survey counts the samples per
// rounded value (a few dozen values), which gives it exactly.
// density_histogram() is this builder over a vector.
class DensityHistogramBuilder {
 public:
  // Throws std::invalid_argument as density_histogram does.
  DensityHistogramBuilder(std::size_t bins, std::optional<double> z_max = std::nullopt);

  void survey(double z);
  // Fixes the range; called once, between the passes.
  void end_survey();
  void bin(double z);
  // Throws std::logic_error when the passes saw different sample counts.
  [[nodiscard]] DensityHistogram finish();

 private:
  std::optional<double> z_max_;
  std::map<double, std::size_t> per_rounded_value_;  // survey: round_up_125(z) -> count
  std::size_t surveyed_ = 0;
  bool surveyed_all_ = false;
  DensityHistogram h_;
  std::vector<std::size_t> count_;
  std::size_t binned_ = 0;
  double sum_ = 0.0;
  double largest_ = -std::numeric_limits<double>::infinity();
};

}  // namespace finepack
