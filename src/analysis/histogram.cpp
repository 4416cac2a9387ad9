#include "analysis/histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace finepack {

double DensityHistogram::integral() const {
  double sum = 0.0;
  for (const double p : density) sum += p * bin_width;
  return sum;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(values.size());
  const double rank = std::clamp(std::ceil(std::clamp(q, 0.0, 1.0) * n), 1.0, n);
  const auto k = static_cast<std::ptrdiff_t>(rank) - 1;
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

double round_up_125(double x) {
  if (!(x > 0.0)) return 0.0;
  double decade = std::pow(10.0, std::floor(std::log10(x)));
  // log10 may land a hair below an exact power of ten; step up if so.
  if (decade * 10.0 <= x) decade *= 10.0;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= x) return m * decade;
  }
  return 10.0 * decade;
}

DensityHistogramBuilder::DensityHistogramBuilder(std::size_t bins, std::optional<double> z_max)
    : z_max_(z_max), count_(bins, 0) {
  if (bins == 0) throw std::invalid_argument("density_histogram: bins must be at least 1");
  if (z_max && !(*z_max > 0.0)) {
    throw std::invalid_argument("density_histogram: z_max must be positive");
  }
}

void DensityHistogramBuilder::survey(double z) {
  ++surveyed_;
  if (!z_max_) ++per_rounded_value_[round_up_125(z)];
}

void DensityHistogramBuilder::end_survey() {
  if (z_max_) {
    h_.z_max = *z_max_;
  } else {
    // quantile()'s nearest rank, found by walking the rounded values upwards.
    const double n = static_cast<double>(surveyed_);
    const auto rank = static_cast<std::size_t>(std::max(std::ceil(kAutoRangeQuantile * n), 1.0));
    double top = 0.0;
    std::size_t below = 0;
    for (const auto& [rounded, count] : per_rounded_value_) {  // none when empty
      below += count;
      if (below >= rank) {
        top = rounded;
        break;
      }
    }
    h_.z_max = top > 0.0 ? top : 1.0;  // empty or all-zero series: any range will do
    per_rounded_value_.clear();
  }
  const std::size_t bins = count_.size();
  h_.bin_width = h_.z_max / static_cast<double>(bins);
  h_.centre.resize(bins);
  for (std::size_t k = 0; k < bins; ++k)
    h_.centre[k] = (static_cast<double>(k) + 0.5) * h_.bin_width;
  surveyed_all_ = true;
}

void DensityHistogramBuilder::bin(double z) {
  ++binned_;
  sum_ += z;
  largest_ = std::max(largest_, z);
  if (!(z >= 0.0 && z <= h_.z_max)) {  // also catches NaN
    ++h_.outside_range;
    return;
  }
  const auto k = std::min(static_cast<std::size_t>(z / h_.bin_width), count_.size() - 1);
  ++count_[k];
}

DensityHistogram DensityHistogramBuilder::finish() {
  if (!surveyed_all_ || binned_ != surveyed_) {
    throw std::logic_error("DensityHistogramBuilder: the two passes saw different samples");
  }
  const std::size_t bins = count_.size();
  h_.samples = binned_;
  h_.density.assign(bins, 0.0);
  if (h_.samples == 0) return h_;
  const double scale = 1.0 / (static_cast<double>(h_.samples) * h_.bin_width);
  for (std::size_t k = 0; k < bins; ++k) h_.density[k] = static_cast<double>(count_[k]) * scale;
  h_.mean = sum_ / static_cast<double>(h_.samples);
  h_.max = largest_;
  return h_;
}

DensityHistogram density_histogram(const std::vector<double>& samples, std::size_t bins,
                                   std::optional<double> z_max) {
  DensityHistogramBuilder b(bins, z_max);
  for (const double z : samples) b.survey(z);
  b.end_survey();
  for (const double z : samples) b.bin(z);
  return b.finish();
}

}  // namespace finepack
