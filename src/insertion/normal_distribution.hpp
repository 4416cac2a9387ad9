// The standard normal distribution and its truncation to an interval: the
// Gaussian (docs/PHYSICS.md section 7) and lognormal size distributions are sampled
// by inverting this cumulative distribution.
#pragma once

namespace finepack {

// Phi(x), the standard normal cumulative distribution.
double normal_cdf(double x);

// Phi^-1(p) for p in (0, 1), accurate to a few ulp (Acklam's rational
// approximation polished by one Halley step on erfc).
double normal_quantile(double p);

// The u-quantile (u in [0, 1)) of a standard normal truncated to
// [alpha, beta], alpha < beta. Works in whichever tail keeps the
// probabilities far from 1, so it stays accurate when the interval lies deep
// in a tail. The result is clamped into [alpha, beta].
double truncated_normal_quantile(double alpha, double beta, double u);

// P(X <= x | alpha <= X <= beta) for a standard normal X.
double truncated_normal_cdf(double alpha, double beta, double x);

}  // namespace finepack
