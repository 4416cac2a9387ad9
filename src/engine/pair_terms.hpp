// A pair's terms on its two particles as two vectors of four doubles, for
// the stepping path's sums (force_pipeline.cpp): the kernel's outputs,
// one array per quantity, turned into one 64-byte record per pair, so that
// adding them to a particle's sums (a record of the same shape) is two
// vector loads, multiplies, adds and stores instead of seven of each.
//
// GCC's vector extensions: plain C++ for the compiler, lowered to AVX2 on
// this machine and to pairs of SSE2 operations on a portable build. Every
// lane is an IEEE operation of its own, so results do not depend on the
// lowering.
#pragma once

#include <cstddef>
#include <cstring>

namespace finepack {

using Lanes4 = double __attribute__((vector_size(32)));
using LaneIndex4 = long long __attribute__((vector_size(32)));

inline Lanes4 load_lanes(const double* from) {
  Lanes4 v;
  std::memcpy(&v, from, sizeof v);
  return v;
}
inline void store_lanes(double* to, Lanes4 v) { std::memcpy(to, &v, sizeof v); }

// Four pairs' values of four quantities in, each quantity's vector holding
// the four pairs; out, each pair's vector holding the four quantities.
inline void transpose_lanes(Lanes4 a, Lanes4 b, Lanes4 c, Lanes4 d, Lanes4 out[4]) {
  const Lanes4 ab_even = __builtin_shuffle(a, b, LaneIndex4{0, 4, 2, 6});  // a0 b0 a2 b2
  const Lanes4 ab_odd = __builtin_shuffle(a, b, LaneIndex4{1, 5, 3, 7});   // a1 b1 a3 b3
  const Lanes4 cd_even = __builtin_shuffle(c, d, LaneIndex4{0, 4, 2, 6});
  const Lanes4 cd_odd = __builtin_shuffle(c, d, LaneIndex4{1, 5, 3, 7});
  out[0] = __builtin_shuffle(ab_even, cd_even, LaneIndex4{0, 1, 4, 5});
  out[1] = __builtin_shuffle(ab_odd, cd_odd, LaneIndex4{0, 1, 4, 5});
  out[2] = __builtin_shuffle(ab_even, cd_even, LaneIndex4{2, 3, 6, 7});
  out[3] = __builtin_shuffle(ab_odd, cd_odd, LaneIndex4{2, 3, 6, 7});
}

// Per pair q, terms[8q ..] = (Fx, Fy, Fz, arm_x) and (arm_y, arm_z, |Fn|, 0):
// the force on i, the torque arm and |Fn| (PackedPairs' outputs). `count`
// is a multiple of 4 (the kernel's padding).
inline void pair_terms(const double* fx, const double* fy, const double* fz, const double* ax,
                       const double* ay, const double* az, const double* fn, std::size_t count,
                       double* terms) {
  const Lanes4 zero{};
  for (std::size_t q = 0; q < count; q += 4) {
    Lanes4 first[4], second[4];
    transpose_lanes(load_lanes(fx + q), load_lanes(fy + q), load_lanes(fz + q), load_lanes(ax + q), first);
    transpose_lanes(load_lanes(ay + q), load_lanes(az + q), load_lanes(fn + q), zero, second);
    for (std::size_t p = 0; p < 4; ++p) {
      store_lanes(terms + 8 * (q + p), first[p]);
      store_lanes(terms + 8 * (q + p) + 4, second[p]);
    }
  }
}

}  // namespace finepack
