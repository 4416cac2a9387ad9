#include "insertion/size_distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/random.hpp"
#include "insertion/normal_distribution.hpp"
#include "insertion/random_streams.hpp"
#include "insertion/tabulated_cdf.hpp"

namespace finepack {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

// Diameters in messages are shown in micrometres, the scale of the paper's
// cases, to 9 significant digits so that 55e-6 m reads "55", not the
// 54.99999999999999 of its binary value times 1e6.
std::string um(double d_m) { return fmt::format("{:.9g}", d_m * 1e6); }

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

void require_diameter(const char* family, const char* name, double d) {
  if (!std::isfinite(d) || d <= 0.0) {
    fail(fmt::format("{}: {} must be a positive, finite diameter in metres (got {})", family, name,
                     d));
  }
}

// A table's end values may miss 0 and 1 by accumulated rounding; anything
// larger is a mistake in the data.
constexpr double kCumulativeEndTolerance = 1e-9;

void validate_range(const char* family, const char* centre_name, double centre, double d_min,
                    double d_max) {
  require_diameter(family, "d_min", d_min);
  require_diameter(family, "d_max", d_max);
  if (d_min >= d_max) {
    fail(fmt::format("{}: d_min ({} um) must be smaller than d_max ({} um)", family, um(d_min),
                     um(d_max)));
  }
  if (centre < d_min || centre > d_max) {
    fail(fmt::format("{}: the range [d_min, d_max] = [{}, {}] um must contain the {} ({} um)",
                     family, um(d_min), um(d_max), centre_name, um(centre)));
  }
}

void validate_one(const Monosized& m) { require_diameter("monosized", "diameter", m.diameter); }

void validate_one(const Bimodal& b) {
  require_diameter("bimodal", "d1", b.d1);
  require_diameter("bimodal", "d2", b.d2);
  if (b.d1 >= b.d2) {
    fail(fmt::format("bimodal: d1 ({} um) must be the smaller size, below d2 ({} um)", um(b.d1),
                     um(b.d2)));
  }
  if (!std::isfinite(b.n1) || !std::isfinite(b.n2) || b.n1 <= 0.0 || b.n2 <= 0.0) {
    fail(
        fmt::format("bimodal: both number-ratio parts must be positive and finite (got {}:{}); "
                    "use monosized for a single size",
                    b.n1, b.n2));
  }
}

void validate_one(const Gaussian& g) {
  require_diameter("gaussian", "mean", g.mean);
  if (!std::isfinite(g.deviation) || g.deviation <= 0.0) {
    fail(
        fmt::format("gaussian: deviation must be positive and finite (got {} m); use monosized for "
                    "a single size",
                    g.deviation));
  }
  validate_range("gaussian", "mean", g.mean, g.d_min, g.d_max);
}

void validate_one(const Lognormal& l) {
  require_diameter("lognormal", "median", l.median);
  if (!std::isfinite(l.geometric_std) || l.geometric_std <= 1.0) {
    fail(
        fmt::format("lognormal: geometric_std (sigma_g) must be a finite number above 1 (got {}); "
                    "sigma_g = 1 would be a single size",
                    l.geometric_std));
  }
  validate_range("lognormal", "median", l.median, l.d_min, l.d_max);
}

void validate_one(const Tabulated& t) {
  const std::size_t n = t.diameters.size();
  if (n != t.cumulative.size()) {
    fail(fmt::format("tabulated: {} diameters but {} cumulative values; give one per row", n,
                     t.cumulative.size()));
  }
  if (n < 2) fail(fmt::format("tabulated: the table needs at least 2 rows (got {})", n));
  for (std::size_t k = 0; k < n; ++k) {
    const double d = t.diameters[k];
    const double c = t.cumulative[k];
    if (!std::isfinite(d) || d <= 0.0) {
      fail(fmt::format("tabulated: row {}: diameter must be positive and finite (got {} m)", k + 1,
                       d));
    }
    if (k > 0 && d <= t.diameters[k - 1]) {
      fail(fmt::format(
          "tabulated: row {}: diameters must be strictly increasing ({} um after {} um)", k + 1,
          um(d), um(t.diameters[k - 1])));
    }
    if (!std::isfinite(c) || c < 0.0 || c > 1.0) {
      fail(
          fmt::format("tabulated: row {}: cumulative fraction must lie in [0, 1] (got {}; give "
                      "fractions, not percent)",
                      k + 1, c));
    }
    if (k > 0 && c < t.cumulative[k - 1]) {
      fail(fmt::format("tabulated: row {}: cumulative fraction must not decrease ({} after {})",
                       k + 1, c, t.cumulative[k - 1]));
    }
  }
  if (t.cumulative.front() > kCumulativeEndTolerance) {
    fail(fmt::format(
        "tabulated: the first cumulative value must be 0 (got {}); add a first row with "
        "the smallest diameter and 0",
        t.cumulative.front()));
  }
  if (std::abs(t.cumulative.back() - 1.0) > kCumulativeEndTolerance) {
    fail(
        fmt::format("tabulated: the last cumulative value must be 1 (got {}); add a last row with "
                    "the largest diameter and 1",
                    t.cumulative.back()));
  }
}

const char* basis_name(CumulativeBasis b) {
  return b == CumulativeBasis::Number ? "number" : "volume";
}

// The standardised truncation bounds of the Gaussian and lognormal families.
struct NormalFrame {
  double centre;  // mean of the normal variable (d or ln d)
  double scale;   // its standard deviation
  double alpha;   // lower bound, standardised
  double beta;    // upper bound, standardised
};

NormalFrame frame(const Gaussian& g) {
  return {g.mean, g.deviation, (g.d_min - g.mean) / g.deviation, (g.d_max - g.mean) / g.deviation};
}

NormalFrame frame(const Lognormal& l) {
  const double mu = std::log(l.median);
  const double s = std::log(l.geometric_std);
  return {mu, s, (std::log(l.d_min) - mu) / s, (std::log(l.d_max) - mu) / s};
}

}  // namespace

void validate(const SizeDistribution& dist) {
  std::visit([](const auto& d) { validate_one(d); }, dist);
}

// The support and cumulative functions validate too: a Tabulated table must
// be well formed before it can be prepared.
double min_diameter(const SizeDistribution& dist) {
  validate(dist);
  return std::visit(
      Overloaded{[](const Monosized& m) { return m.diameter; },
                 [](const Bimodal& b) { return b.d1; }, [](const Gaussian& g) { return g.d_min; },
                 [](const Lognormal& l) { return l.d_min; },
                 [](const Tabulated& t) { return TabulatedNumberCdf(t).min_diameter(); }},
      dist);
}

double max_diameter(const SizeDistribution& dist) {
  validate(dist);
  return std::visit(
      Overloaded{[](const Monosized& m) { return m.diameter; },
                 [](const Bimodal& b) { return b.d2; }, [](const Gaussian& g) { return g.d_max; },
                 [](const Lognormal& l) { return l.d_max; },
                 [](const Tabulated& t) { return TabulatedNumberCdf(t).max_diameter(); }},
      dist);
}

double number_cdf(const SizeDistribution& dist, double d) {
  validate(dist);
  return std::visit(
      Overloaded{[d](const Monosized& m) { return d < m.diameter ? 0.0 : 1.0; },
                 [d](const Bimodal& b) {
                   if (d < b.d1) return 0.0;
                   if (d < b.d2) return b.n1 / (b.n1 + b.n2);
                   return 1.0;
                 },
                 [d](const Gaussian& g) {
                   const NormalFrame f = frame(g);
                   return truncated_normal_cdf(f.alpha, f.beta, (d - f.centre) / f.scale);
                 },
                 [d](const Lognormal& l) {
                   if (d <= 0.0) return 0.0;
                   const NormalFrame f = frame(l);
                   return truncated_normal_cdf(f.alpha, f.beta, (std::log(d) - f.centre) / f.scale);
                 },
                 [d](const Tabulated& t) { return TabulatedNumberCdf(t).cdf(d); }},
      dist);
}

std::string describe(const SizeDistribution& dist) {
  return std::visit(
      Overloaded{[](const Monosized& m) { return fmt::format("monosized: {} um", um(m.diameter)); },
                 [](const Bimodal& b) {
                   return fmt::format("bimodal: {}:{} um in number ratio {}:{}", um(b.d1), um(b.d2),
                                      b.n1, b.n2);
                 },
                 [](const Gaussian& g) {
                   return fmt::format(
                       "gaussian: mean {} um, deviation {} um, truncated to [{}, {}] um",
                       um(g.mean), um(g.deviation), um(g.d_min), um(g.d_max));
                 },
                 [](const Lognormal& l) {
                   return fmt::format(
                       "lognormal: median {} um, geometric std {}, truncated to [{}, {}] um",
                       um(l.median), l.geometric_std, um(l.d_min), um(l.d_max));
                 },
                 [](const Tabulated& t) {
                   if (t.diameters.empty()) return std::string("tabulated: empty table");
                   return fmt::format("tabulated ({} basis): {} rows from {} to {} um",
                                      basis_name(t.basis), t.diameters.size(),
                                      um(t.diameters.front()), um(t.diameters.back()));
                 }},
      dist);
}

BimodalCounts bimodal_counts(const Bimodal& b, std::size_t count) {
  // The paper's bimodal cases fix the number ratio exactly (docs/PHYSICS.md
  // section 7); silently rounding would change the case, so refuse instead.
  const double parts = b.n1 + b.n2;
  const double exact = static_cast<double>(count) * b.n1 / parts;
  const double whole = std::round(exact);
  // The ratio parts may be decimals (0.8:0.2), whose binary rounding leaves
  // a relative error of a few ulp in `exact`.
  if (std::abs(exact - whole) > 1e-9 * std::max(1.0, exact)) {
    fail(
        fmt::format("bimodal: {} particles cannot be split {}:{} into whole counts; "
                    "{}*{}/{} = {} is not a whole number. Choose a particle count (nx*ny*nz) "
                    "that the ratio divides, or another ratio",
                    count, b.n1, b.n2, count, b.n1, parts, exact));
  }
  const auto small = static_cast<std::size_t>(whole);
  return {small, count - small};
}

std::vector<double> sample_diameters(const SizeDistribution& dist, std::size_t count,
                                     std::uint64_t seed) {
  validate(dist);
  std::vector<double> out;
  out.reserve(count);

  // Continuous families: the i-th diameter is quantile(u_i), u_i keyed by
  // (seed, kDiameter, i) only.
  const auto by_index = [&](const auto& quantile) {
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(quantile(uniform01(seed, random_stream::kDiameter, i)));
    }
  };

  std::visit(Overloaded{[&](const Monosized& m) { out.assign(count, m.diameter); },
                        [&](const Bimodal& b) {
                          const BimodalCounts n = bimodal_counts(b, count);
                          out.assign(n.small, b.d1);
                          out.insert(out.end(), n.large, b.d2);
                        },
                        [&](const Gaussian& g) {
                          const NormalFrame f = frame(g);
                          by_index([&](double u) {
                            const double d =
                                f.centre + f.scale * truncated_normal_quantile(f.alpha, f.beta, u);
                            return std::clamp(d, g.d_min, g.d_max);
                          });
                        },
                        [&](const Lognormal& l) {
                          const NormalFrame f = frame(l);
                          by_index([&](double u) {
                            const double d = std::exp(
                                f.centre + f.scale * truncated_normal_quantile(f.alpha, f.beta, u));
                            return std::clamp(d, l.d_min, l.d_max);
                          });
                        },
                        [&](const Tabulated& t) {
                          const TabulatedNumberCdf cdf(t);
                          by_index([&](double u) { return cdf.quantile(u); });
                        }},
             dist);
  return out;
}

}  // namespace finepack
