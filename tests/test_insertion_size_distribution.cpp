// Size distributions (docs/PHYSICS.md section 7): exact bimodal counts, the moments
// and shape of the continuous families, tabulated tables on number and
// volume basis, and the validation messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "insertion/size_distribution.hpp"

namespace finepack {
namespace {

constexpr double kUm = 1e-6;

// The message of the std::invalid_argument that `f` throws ("" if none).
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Phi and phi, written here from std::erfc so the checks do not reuse the
// library's own code.
double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi); }
double Phi(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// Mean and variance of a normal(mu, s) truncated to [a, b] (the standard
// closed forms, e.g. Johnson, Kotz & Balakrishnan):
//   Z = Phi(beta) - Phi(alpha), alpha = (a - mu)/s, beta = (b - mu)/s
//   mean = mu + s (phi(alpha) - phi(beta)) / Z
//   var  = s^2 [1 + (alpha phi(alpha) - beta phi(beta)) / Z - ((phi(alpha) - phi(beta)) / Z)^2]
struct Moments {
  double mean;
  double var;
};
Moments truncated_normal_moments(double mu, double s, double a, double b) {
  const double al = (a - mu) / s;
  const double be = (b - mu) / s;
  const double z = Phi(be) - Phi(al);
  const double r = (phi(al) - phi(be)) / z;
  return {mu + s * r, s * s * (1.0 + (al * phi(al) - be * phi(be)) / z - r * r)};
}

// Sample mean and variance of xs, and the standard errors of both. The
// variance's standard error sqrt((m4 - var^2) / n) uses the sample fourth
// central moment, so it holds for any shape.
struct SampleStats {
  double mean, var, se_mean, se_var;
};
SampleStats sample_stats(const std::vector<double>& xs) {
  const double n = static_cast<double>(xs.size());
  double mean = 0.0;
  for (double x : xs) mean += x;
  mean /= n;
  double m2 = 0.0, m4 = 0.0;
  for (double x : xs) {
    const double d2 = (x - mean) * (x - mean);
    m2 += d2;
    m4 += d2 * d2;
  }
  m2 /= n;
  m4 /= n;
  return {mean, m2, std::sqrt(m2 / n), std::sqrt((m4 - m2 * m2) / n)};
}

// Kolmogorov-Smirnov distance between the sample and a cumulative F.
template <class F>
double ks_distance(std::vector<double> xs, F&& cdf) {
  std::sort(xs.begin(), xs.end());
  const double n = static_cast<double>(xs.size());
  double d = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double f = cdf(xs[i]);
    d = std::max({d, std::abs(f - i / n), std::abs((i + 1) / n - f)});
  }
  return d;
}
// The KS critical value at significance 0.001 is 1.95 / sqrt(n).
double ks_bound(std::size_t n) { return 1.95 / std::sqrt(static_cast<double>(n)); }

std::vector<double> in_um(std::vector<double> ds) {
  for (double& d : ds) d /= kUm;
  return ds;
}

// --- bimodal ------------------------------------------------------------

TEST(InsertionSizeDistribution, BimodalGivesExactCountsSmallFirst) {
  struct Case {
    double n1, n2;
    std::ptrdiff_t small;
  };
  const Case cases[] = {{2, 8, 900},  {4, 6, 1800},     {5, 5, 2250},
                        {8, 2, 3600}, {0.8, 0.2, 3600}, {1, 2, 1500}};
  for (const Case& c : cases) {
    const Bimodal b{50 * kUm, 100 * kUm, c.n1, c.n2};
    const std::vector<double> d = sample_diameters(b, 4500, 1);
    ASSERT_EQ(d.size(), 4500u);
    EXPECT_EQ(std::count(d.begin(), d.end(), 50 * kUm), c.small) << c.n1 << ":" << c.n2;
    EXPECT_EQ(std::count(d.begin(), d.end(), 100 * kUm), 4500 - c.small) << c.n1 << ":" << c.n2;
    EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
  }
}

TEST(InsertionSizeDistribution, BimodalRefusesCountsThatAreNotWhole) {
  const std::string msg = invalid_argument_message([] {
    sample_diameters(Bimodal{50 * kUm, 60 * kUm, 5, 5}, 4501, 1);
  });
  EXPECT_NE(msg.find("bimodal: 4501 particles cannot be split 5:5 into whole counts"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("4501*5/10 = 2250.5"), std::string::npos) << msg;
  EXPECT_NE(invalid_argument_message([] {
              bimodal_counts(Bimodal{50 * kUm, 60 * kUm, 4, 7}, 4500);
            }),
            "");
}

// --- Gaussian and lognormal ----------------------------------------------

// The truncated sample mean and variance agree with the closed forms within 5
// standard errors (see sample_stats); with n = 200000 that is a relative
// accuracy of about 1e-3 on the mean's offset, tight enough to catch a wrong
// truncation (sampling the untruncated normal and clipping would move the
// variance by tens of standard errors).
TEST(InsertionSizeDistribution, GaussianMomentsMatchTruncatedNormal) {
  const std::size_t n = 200000;
  const Gaussian cases[] = {
      {55 * kUm, 5 * kUm, 50 * kUm, 60 * kUm},  // the paper's widest 50-60 case: +-1 S
      {55 * kUm, 1 * kUm, 50 * kUm, 60 * kUm},  // barely truncated
      {55 * kUm, 3 * kUm, 52 * kUm, 70 * kUm},  // asymmetric: shifts the mean up
  };
  for (const Gaussian& g : cases) {
    const std::vector<double> d = in_um(sample_diameters(g, n, 777));
    const Moments m =
        truncated_normal_moments(g.mean / kUm, g.deviation / kUm, g.d_min / kUm, g.d_max / kUm);
    const SampleStats s = sample_stats(d);
    EXPECT_NEAR(s.mean, m.mean, 5.0 * s.se_mean) << describe(g);
    EXPECT_NEAR(s.var, m.var, 5.0 * s.se_var) << describe(g);
    const double ks = ks_distance(d, [&](double x) {
      return (Phi((x - g.mean / kUm) / (g.deviation / kUm)) -
              Phi((g.d_min - g.mean) / g.deviation)) /
             (Phi((g.d_max - g.mean) / g.deviation) - Phi((g.d_min - g.mean) / g.deviation));
    });
    EXPECT_LT(ks, ks_bound(n)) << describe(g);
  }
}

TEST(InsertionSizeDistribution, LognormalLogMomentsMatchTruncatedNormal) {
  const std::size_t n = 200000;
  const Lognormal l{40 * kUm, 1.5, 20 * kUm, 100 * kUm};
  const std::vector<double> d = sample_diameters(l, n, 5);
  std::vector<double> logs;
  for (double x : d) logs.push_back(std::log(x / kUm));
  const Moments m =
      truncated_normal_moments(std::log(40.0), std::log(1.5), std::log(20.0), std::log(100.0));
  const SampleStats s = sample_stats(logs);
  EXPECT_NEAR(s.mean, m.mean, 5.0 * s.se_mean);
  EXPECT_NEAR(s.var, m.var, 5.0 * s.se_var);
}

TEST(InsertionSizeDistribution, SamplesStayInsideTheSupport) {
  const SizeDistribution dists[] = {
      Gaussian{75 * kUm, 5 * kUm, 50 * kUm, 100 * kUm},
      Gaussian{55 * kUm, 40 * kUm, 50 * kUm, 60 * kUm},  // nearly uniform
      Lognormal{30 * kUm, 3.0, 29 * kUm, 31 * kUm},
      Tabulated{{10 * kUm, 20 * kUm, 40 * kUm}, {0.0, 0.5, 1.0}, CumulativeBasis::Volume},
  };
  for (const SizeDistribution& dist : dists) {
    for (double d : sample_diameters(dist, 50000, 3)) {
      ASSERT_GE(d, min_diameter(dist)) << describe(dist);
      ASSERT_LE(d, max_diameter(dist)) << describe(dist);
    }
  }
}

// The i-th diameter depends only on the seed and i (counter-based sampling).
TEST(InsertionSizeDistribution, ContinuousSamplingIsKeyedByParticleIndex) {
  const Gaussian g{65 * kUm, 3 * kUm, 50 * kUm, 80 * kUm};
  const std::vector<double> few = sample_diameters(g, 100, 42);
  const std::vector<double> many = sample_diameters(g, 1000, 42);
  EXPECT_TRUE(std::equal(few.begin(), few.end(), many.begin()));
  EXPECT_EQ(few, sample_diameters(g, 100, 42));
  EXPECT_NE(few, sample_diameters(g, 100, 43));
}

// --- tabulated -------------------------------------------------------------

// A number-basis table, including a flat stretch where no particle may fall,
// is reproduced: KS distance to the table's piecewise-linear cumulative below
// the 0.1% critical value.
TEST(InsertionSizeDistribution, TabulatedNumberBasisReproducesItsCumulative) {
  const std::vector<double> dt = {20, 30, 45, 60, 90, 120};
  const std::vector<double> qt = {0.0, 0.1, 0.4, 0.4, 0.85, 1.0};
  Tabulated t{{}, qt, CumulativeBasis::Number};
  for (double d : dt) t.diameters.push_back(d * kUm);
  const std::size_t n = 100000;
  const std::vector<double> d = in_um(sample_diameters(t, n, 8));
  const auto table_cdf = [&](double x) {
    if (x <= dt.front()) return 0.0;
    if (x >= dt.back()) return 1.0;
    std::size_t k = 0;
    while (dt[k + 1] < x) ++k;
    return qt[k] + (qt[k + 1] - qt[k]) * (x - dt[k]) / (dt[k + 1] - dt[k]);
  };
  EXPECT_LT(ks_distance(d, table_cdf), ks_bound(n));
  EXPECT_EQ(std::count_if(d.begin(), d.end(),
                          [](double x) { return x > 45.0 + 1e-9 && x < 60.0 - 1e-9; }),
            0);
  EXPECT_NEAR(number_cdf(t, 37.5 * kUm), 0.25, 1e-12);
}

// A narrow volume-basis table behaves like one size: every sample inside,
// and the number mean equals the closed form for n(d) ~ d^-3 on [a, b],
// 2ab / (a + b).
TEST(InsertionSizeDistribution, TabulatedVolumeBasisNarrowTableIsNearlyMonosized) {
  const double a = 49.9, b = 50.1;
  const Tabulated t{{a * kUm, b * kUm}, {0.0, 1.0}, CumulativeBasis::Volume};
  const std::vector<double> d = in_um(sample_diameters(t, 100000, 9));
  for (double x : d) {
    ASSERT_GE(x, a - 1e-9);
    ASSERT_LE(x, b + 1e-9);
  }
  const SampleStats s = sample_stats(d);
  EXPECT_NEAR(s.mean, 2 * a * b / (a + b), 5.0 * s.se_mean);
}

// A wide volume-basis segment [50, 100] um: the number cumulative is
// (1/a^2 - 1/d^2) / (1/a^2 - 1/b^2), far from linear (0.74 at 75 um against
// the table's 0.5), and the volume-weighted cumulative of the samples gives
// the table back.
TEST(InsertionSizeDistribution, TabulatedVolumeBasisConvertsToNumberSampling) {
  const double a = 50, b = 100;
  const Tabulated t{{a * kUm, b * kUm}, {0.0, 1.0}, CumulativeBasis::Volume};
  const std::size_t n = 200000;
  const std::vector<double> d = in_um(sample_diameters(t, n, 10));
  const auto number = [&](double x) {
    return (1 / (a * a) - 1 / (x * x)) / (1 / (a * a) - 1 / (b * b));
  };
  EXPECT_LT(ks_distance(d, number), ks_bound(n));
  EXPECT_NEAR(number_cdf(t, 75 * kUm), number(75), 1e-12);

  double total = 0.0, below = 0.0;
  for (double x : d) {
    total += x * x * x;
    if (x <= 75.0) below += x * x * x;
  }
  EXPECT_NEAR(below / total, 0.5, 0.01);
}

// Half the volume near 50 um, half near 100 um: by number the small cluster
// outweighs the large one by about (100/50)^3 = 8; exactly, by the ratio of
// the segments' closed-form weights dQv (a + b) / (2 a^2 b^2).
TEST(InsertionSizeDistribution, TabulatedVolumeBasisWeighsSegmentsByInverseCube) {
  const Tabulated t{
      {50 * kUm, 51 * kUm, 100 * kUm, 101 * kUm}, {0.0, 0.5, 0.5, 1.0}, CumulativeBasis::Volume};
  const auto weight = [](double a, double b) { return 0.5 * (a + b) / (2 * a * a * b * b); };
  const double small = weight(50, 51) / (weight(50, 51) + weight(100, 101));
  const std::size_t n = 100000;
  const std::vector<double> d = sample_diameters(t, n, 11);
  const double frac = static_cast<double>(std::count_if(d.begin(), d.end(),
                                                        [](double x) { return x < 75 * kUm; })) /
                      n;
  EXPECT_NEAR(frac, small, 5.0 * std::sqrt(small * (1 - small) / n));
  EXPECT_GT(small, 0.88);  // the conversion is not a no-op
  EXPECT_EQ(max_diameter(t), 101 * kUm);
  EXPECT_EQ(min_diameter(t), 50 * kUm);
}

TEST(InsertionSizeDistribution, TabulatedSupportSkipsEmptyEndRows) {
  const Tabulated t{
      {10 * kUm, 20 * kUm, 30 * kUm, 40 * kUm}, {0.0, 0.0, 1.0, 1.0}, CumulativeBasis::Number};
  EXPECT_EQ(min_diameter(t), 20 * kUm);
  EXPECT_EQ(max_diameter(t), 30 * kUm);
}

// --- the rest of the API ---------------------------------------------------

TEST(InsertionSizeDistribution, MonosizedAndSupportAndDescribe) {
  EXPECT_EQ(sample_diameters(Monosized{50 * kUm}, 3, 1), (std::vector<double>(3, 50 * kUm)));
  EXPECT_EQ(max_diameter(Bimodal{50 * kUm, 80 * kUm, 1, 1}), 80 * kUm);
  EXPECT_EQ(min_diameter(Gaussian{55 * kUm, 1 * kUm, 50 * kUm, 60 * kUm}), 50 * kUm);
  EXPECT_EQ(describe(Gaussian{55 * kUm, 2 * kUm, 50 * kUm, 60 * kUm}),
            "gaussian: mean 55 um, deviation 2 um, truncated to [50, 60] um");
  EXPECT_EQ(describe(Bimodal{50 * kUm, 100 * kUm, 8, 2}), "bimodal: 50:100 um in number ratio 8:2");
  EXPECT_DOUBLE_EQ(number_cdf(Bimodal{50 * kUm, 100 * kUm, 8, 2}, 70 * kUm), 0.8);
}

TEST(InsertionSizeDistribution, ValidationNamesTheProblem) {
  const double nan = std::nan("");
  const std::pair<SizeDistribution, std::string> bad[] = {
      {Monosized{0.0}, "monosized: diameter must be a positive, finite diameter"},
      {Monosized{nan}, "monosized: diameter must be a positive, finite"},
      {Monosized{INFINITY}, "monosized: diameter must be a positive, finite"},
      {Bimodal{60 * kUm, 50 * kUm, 1, 1}, "bimodal: d1 (60 um) must be the smaller size"},
      {Bimodal{50 * kUm, 50 * kUm, 1, 1}, "bimodal: d1 (50 um) must be the smaller size"},
      {Bimodal{50 * kUm, 60 * kUm, 0, 1}, "bimodal: both number-ratio parts must be positive"},
      {Bimodal{50 * kUm, 60 * kUm, 1, -2}, "bimodal: both number-ratio parts must be positive"},
      {Bimodal{-50 * kUm, 60 * kUm, 1, 1}, "bimodal: d1 must be a positive"},
      {Gaussian{55 * kUm, 0.0, 50 * kUm, 60 * kUm}, "gaussian: deviation must be positive"},
      {Gaussian{55 * kUm, 1 * kUm, 56 * kUm, 60 * kUm}, "must contain the mean (55 um)"},
      {Gaussian{55 * kUm, 1 * kUm, 50 * kUm, 54 * kUm}, "must contain the mean (55 um)"},
      {Gaussian{55 * kUm, 1 * kUm, 60 * kUm, 50 * kUm},
       "gaussian: d_min (60 um) must be smaller than d_max"},
      {Gaussian{55 * kUm, 1 * kUm, 0.0, 60 * kUm}, "gaussian: d_min must be a positive"},
      {Lognormal{40 * kUm, 1.0, 20 * kUm, 60 * kUm},
       "lognormal: geometric_std (sigma_g) must be a finite number above 1"},
      {Lognormal{40 * kUm, 2.0, 50 * kUm, 60 * kUm}, "must contain the median (40 um)"},
      {Tabulated{{1 * kUm}, {0.0, 1.0}, CumulativeBasis::Number},
       "tabulated: 1 diameters but 2 cumulative values"},
      {Tabulated{{1 * kUm}, {1.0}, CumulativeBasis::Number}, "at least 2 rows"},
      {Tabulated{{2 * kUm, 1 * kUm}, {0.0, 1.0}, CumulativeBasis::Number},
       "row 2: diameters must be strictly increasing"},
      {Tabulated{{1 * kUm, 2 * kUm, 3 * kUm}, {0.0, 0.6, 0.5}, CumulativeBasis::Number},
       "row 3: cumulative fraction must not decrease"},
      {Tabulated{{1 * kUm, 2 * kUm}, {0.0, 100.0}, CumulativeBasis::Number},
       "row 2: cumulative fraction must lie in [0, 1]"},
      {Tabulated{{1 * kUm, 2 * kUm}, {0.0, 0.9}, CumulativeBasis::Volume},
       "the last cumulative value must be 1"},
      {Tabulated{{1 * kUm, 2 * kUm}, {0.1, 1.0}, CumulativeBasis::Volume},
       "the first cumulative value must be 0"},
      {Tabulated{{0.0, 2 * kUm}, {0.0, 1.0}, CumulativeBasis::Number},
       "row 1: diameter must be positive"},
  };
  for (const auto& [dist, expected] : bad) {
    const std::string msg = invalid_argument_message([&] { validate(dist); });
    EXPECT_NE(msg.find(expected), std::string::npos)
        << "expected '" << expected << "', got '" << msg << "'";
    // sampling validates too
    EXPECT_THROW(sample_diameters(dist, 10, 1), std::invalid_argument) << expected;
  }
  EXPECT_NO_THROW(
      validate(Gaussian{55 * kUm, 1 * kUm, 55 * kUm, 60 * kUm}));  // mean on the edge is fine
}

}  // namespace
}  // namespace finepack
