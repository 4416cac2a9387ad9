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

// The cube root of x >= 0 (finite, normal or zero), within 5 ulp: x y^2
// with y = x^(-1/3) by four Newton steps y (4 - x y^3) / 3 from a first
// guess made of the exponent bits (the magic constant sets the guess's
// error, at most 3.4 %; each step squares it). Multiplications only, no
// division, and integer operations that GCC vectorises (the exponent's
// division by 3 as a multiplication), so that a law with cube roots (JKR's)
// vectorises and stays cheap; std::cbrt is a library call that keeps the
// loop around it scalar.
namespace cube_root {
inline constexpr std::uint64_t kMagic = 0x553ef1aa;         // (4/3) (1023 - 0.0449) 2^20
inline constexpr std::uint64_t kDivideBy3 = 0xAAAAAAABull;  // (h * this) >> 33 == h / 3
}  // namespace cube_root

inline double cbrt(double x) {
  using namespace cube_root;
  const std::uint64_t high = std::bit_cast<std::uint64_t>(x) >> 32;
  double y = std::bit_cast<double>((kMagic - ((high * kDivideBy3) >> 33)) << 32);
  for (int step = 0; step < 4; ++step) y = y * (4.0 - x * (y * y * y)) * (1.0 / 3.0);
  return x > 0.0 ? x * y * y : 0.0;  // at x = 0 the steps overflow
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
  const __m256i guess = _mm256_sub_epi64(
      _mm256_set1_epi64x(kMagic),
      _mm256_srli_epi64(_mm256_mul_epu32(high, _mm256_set1_epi64x(kDivideBy3)), 33));
  __m256d y = _mm256_castsi256_pd(_mm256_slli_epi64(guess, 32));
  for (int step = 0; step < 4; ++step) y = y * (4.0 - x * (y * y * y)) * (1.0 / 3.0);
  return select(_mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_GT_OQ), x * y * y, _mm256_setzero_pd());
}
#endif

}  // namespace finepack::lanes
