// The few lane operations that a law needs beyond + - * /, for one double
// and, on machines with AVX2, for four (__m256d): so that a law written once
// serves the scalar paths and the four-wide ones. Each is a fixed sequence
// of IEEE operations per lane, so a law computes the same bits lane by lane
// as for one double, and the same in a loop that the compiler vectorises.
// Comparisons give a mask (bool, or a lane mask); `select(mask, yes, no)`.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace finepack::lanes {

inline double sqrt(double a) { return std::sqrt(a); }
inline bool less(double a, double b) { return a < b; }
inline bool at_least(double a, double b) { return a >= b; }
// Not a <= b: true for NaN, as the laws' early returns `if (a <= b)` read.
inline bool not_at_most(double a, double b) { return !(a <= b); }
inline bool not_equal(double a, double b) { return !(a == b); }
inline bool both(bool a, bool b) { return a && b; }
inline bool either(bool a, bool b) { return a || b; }
inline double abs(double a) { return std::fabs(a); }
inline double select(bool mask, double yes, double no) { return mask ? yes : no; }
inline double broadcast(double a, double /*like*/) { return a; }

// The cube root of x >= 0 (finite, normal or zero), within 1 ulp or so:
// fdlibm's (and musl's) method, a first guess from the exponent bits, a
// polynomial to 23 bits and one Newton step, without its branches for
// subnormal, infinite and negative x. Written with integer operations that
// GCC vectorises (the exponent's division by 3 as a multiplication), so
// that a law with a cube root (JKR's) vectorises with it; std::cbrt is a
// library call that keeps the loop around it scalar.
namespace cube_root {
inline constexpr std::uint64_t kThirdOfExponent = 715094163;  // (1023 - 1023/3 - 0.033) 2^20
inline constexpr std::uint64_t kDivideBy3 = 0xAAAAAAABull;    // (h * this) >> 33 == h / 3
inline constexpr double kP0 = 1.87595182427177009643, kP1 = -1.88497979543377169875,
                        kP2 = 1.621429720105354466140, kP3 = -0.758397934778766047437,
                        kP4 = 0.145996192886612446982;
}  // namespace cube_root

inline double cbrt(double x) {
  using namespace cube_root;
  const std::uint64_t high = std::bit_cast<std::uint64_t>(x) >> 32;
  double t = std::bit_cast<double>((((high * kDivideBy3) >> 33) + kThirdOfExponent) << 32);
  const double r = (t * t) * (t / x);  // t^3 / x, near 1
  t = t * ((kP0 + r * (kP1 + r * kP2)) + ((r * r) * r) * (kP3 + r * kP4));
  // Rounded to 21 bits, so that t * t below is exact.
  t = std::bit_cast<double>((std::bit_cast<std::uint64_t>(t) + 0x80000000ull) &
                            0xffffffffc0000000ull);
  const double s = t * t;
  const double q = (x / s - t) / (t + t + x / s);  // one Newton step
  return x > 0.0 ? t + t * q : 0.0;
}

#if defined(__AVX2__)
inline __m256d sqrt(__m256d a) { return _mm256_sqrt_pd(a); }
inline __m256d less(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline __m256d at_least(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
inline __m256d not_at_most(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_NLE_UQ); }
inline __m256d not_equal(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ); }
inline __m256d both(__m256d a, __m256d b) { return _mm256_and_pd(a, b); }
inline __m256d either(__m256d a, __m256d b) { return _mm256_or_pd(a, b); }
inline __m256d abs(__m256d a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
inline __m256d select(__m256d mask, __m256d yes, __m256d no) {
  return _mm256_blendv_pd(no, yes, mask);
}
inline __m256d broadcast(double a, __m256d /*like*/) { return _mm256_set1_pd(a); }

// cbrt(double) lane by lane, the same operations.
inline __m256d cbrt(__m256d x) {
  using namespace cube_root;
  const __m256i high = _mm256_srli_epi64(_mm256_castpd_si256(x), 32);
  const __m256i third = _mm256_add_epi64(
      _mm256_srli_epi64(_mm256_mul_epu32(high, _mm256_set1_epi64x(kDivideBy3)), 33),
      _mm256_set1_epi64x(kThirdOfExponent));
  __m256d t = _mm256_castsi256_pd(_mm256_slli_epi64(third, 32));
  const __m256d r = (t * t) * (t / x);
  t = t * ((kP0 + r * (kP1 + r * kP2)) + ((r * r) * r) * (kP3 + r * kP4));
  t = _mm256_castsi256_pd(
      _mm256_and_si256(_mm256_add_epi64(_mm256_castpd_si256(t), _mm256_set1_epi64x(0x80000000)),
                       _mm256_set1_epi64x(static_cast<long long>(0xffffffffc0000000ull))));
  const __m256d s = t * t;
  const __m256d q = (x / s - t) / (t + t + x / s);
  return select(_mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_GT_OQ), t + t * q, _mm256_setzero_pd());
}
#endif

}  // namespace finepack::lanes
