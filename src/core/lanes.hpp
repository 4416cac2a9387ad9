// The few lane operations that a law needs beyond + - * /, for one double
// and, on machines with AVX2, for four (__m256d): so that a law written once
// serves the scalar paths and the four-wide ones. Each is one IEEE operation
// per lane, so a law computes the same bits lane by lane as for one double.
// Comparisons give a mask (bool, or a lane mask); `select(mask, yes, no)`.
#pragma once

#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace finepack::lanes {

inline double sqrt(double a) { return std::sqrt(a); }
inline bool less(double a, double b) { return a < b; }
// Not a <= b: true for NaN, as the laws' early returns `if (a <= b)` read.
inline bool not_at_most(double a, double b) { return !(a <= b); }
inline bool not_equal(double a, double b) { return !(a == b); }
inline bool both(bool a, bool b) { return a && b; }
inline double select(bool mask, double yes, double no) { return mask ? yes : no; }
inline double broadcast(double a, double /*like*/) { return a; }

#if defined(__AVX2__)
inline __m256d sqrt(__m256d a) { return _mm256_sqrt_pd(a); }
inline __m256d less(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline __m256d not_at_most(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_NLE_UQ); }
inline __m256d not_equal(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ); }
inline __m256d both(__m256d a, __m256d b) { return _mm256_and_pd(a, b); }
inline __m256d select(__m256d mask, __m256d yes, __m256d no) {
  return _mm256_blendv_pd(no, yes, mask);
}
inline __m256d broadcast(double a, __m256d /*like*/) { return _mm256_set1_pd(a); }
#endif

}  // namespace finepack::lanes
