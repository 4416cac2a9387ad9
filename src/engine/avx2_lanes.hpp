// Four doubles at a time with AVX2 intrinsics: the helpers the four-wide
// forms of the pair finder and the closing pass share (pair_finder.hpp,
// closing_pass.hpp). Each is a fixed set of loads, shuffles or IEEE
// operations per lane, so a four-wide form computes what its scalar form
// does, lane for lane. Only on machines with AVX2 (-march=native here);
// elsewhere the scalar forms run.
#pragma once

#if defined(__AVX2__)
#include <immintrin.h>

#include <cstdint>
#include <cstring>

#include "core/vec3.hpp"

namespace finepack::avx2 {

// The x, y and z of four particles' vectors, one lane per particle.
struct Vec3Lanes {
  __m256d x, y, z;
};

inline Vec3Lanes gather(const Vec3* base, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                        std::uint32_t d) {
  const double *pa = &base[a].x, *pb = &base[b].x, *pc = &base[c].x, *pd = &base[d].x;
  const __m256d xy_ac =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(pa)), _mm_loadu_pd(pc), 1);
  const __m256d xy_bd =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(pb)), _mm_loadu_pd(pd), 1);
  const __m128d z_ab = _mm_loadh_pd(_mm_load_sd(pa + 2), pb + 2);
  const __m128d z_cd = _mm_loadh_pd(_mm_load_sd(pc + 2), pd + 2);
  return {_mm256_unpacklo_pd(xy_ac, xy_bd), _mm256_unpackhi_pd(xy_ac, xy_bd),
          _mm256_insertf128_pd(_mm256_castpd128_pd256(z_ab), z_cd, 1)};
}

inline __m256d gather(const double* base, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                      std::uint32_t d) {
  return _mm256_set_pd(base[d], base[c], base[b], base[a]);
}

// A periodic length l and the bounds +-l/2 in every lane, made once per
// loop: made per call from a length in memory, they cost a reload and three
// broadcasts per axis and four entries (the loops' stores may alias it).
struct ImageLanes {
  __m256d half, minus_half, length;
  explicit ImageLanes(double l)
      : half(_mm256_set1_pd(0.5 * l)),
        minus_half(_mm256_set1_pd(-(0.5 * l))),
        length(_mm256_set1_pd(l)) {}
};

inline __m256d nearest_image_select(__m256d d, const ImageLanes& l) {
  d = _mm256_blendv_pd(d, _mm256_sub_pd(d, l.length), _mm256_cmp_pd(d, l.half, _CMP_GT_OQ));
  d = _mm256_blendv_pd(d, _mm256_add_pd(d, l.length), _mm256_cmp_pd(d, l.minus_half, _CMP_LT_OQ));
  return d;
}

// Four consecutive Vec3 (12 doubles) as their x, y and z lanes, and back.
inline Vec3Lanes load_consecutive(const Vec3* from) {
  const double* p = &from->x;
  const __m256d a = _mm256_loadu_pd(p), b = _mm256_loadu_pd(p + 4), c = _mm256_loadu_pd(p + 8);
  const __m256d xy_xy = _mm256_blend_pd(a, b, 0b1100);       // x0 y0 x2 y2
  const __m256d yz_yz = _mm256_blend_pd(b, c, 0b1100);       // y1 z1 y3 z3
  const __m256d zx_zx = _mm256_permute2f128_pd(a, c, 0x21);  // z0 x1 z2 x3
  return {_mm256_shuffle_pd(xy_xy, zx_zx, 0b1010), _mm256_shuffle_pd(xy_xy, yz_yz, 0b0101),
          _mm256_shuffle_pd(zx_zx, yz_yz, 0b1010)};
}

inline void store_consecutive(Vec3* to, const Vec3Lanes& l) {
  double* p = &to->x;
  const __m256d xy_xy = _mm256_shuffle_pd(l.x, l.y, 0b0000);
  const __m256d yz_yz = _mm256_shuffle_pd(l.y, l.z, 0b1111);
  const __m256d zx_zx = _mm256_shuffle_pd(l.z, l.x, 0b1010);
  _mm256_storeu_pd(p, _mm256_permute2f128_pd(xy_xy, zx_zx, 0x20));
  _mm256_storeu_pd(p + 4, _mm256_permute2f128_pd(yz_yz, xy_xy, 0x30));
  _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(zx_zx, yz_yz, 0x31));
}

// Raises `into` to the largest of the four lanes where that is larger.
inline void raise_to_max_lane(double& into, __m256d v) {
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, v);
  for (const double lane : lanes) into = into > lane ? into : lane;
}

// Four flags of 0 or 1 (list entries k .. k + 3) as a mask of lanes, bit q
// for flag q. The multiply moves byte q's bit (bit 8q) to bit 28 + q; its
// other products land on distinct bits below 28 or past bit 31, so nothing
// carries (two instructions, against nine for shifts and ors).
inline unsigned flag_lanes(const std::uint8_t* four_flags) {
  std::uint32_t flags;
  std::memcpy(&flags, four_flags, sizeof flags);
  return (flags * 0x10204080u) >> 28;
}

}  // namespace finepack::avx2
#endif
