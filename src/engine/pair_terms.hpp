// A pair's terms on each of its two particles as two vectors of four
// doubles, for the stepping path's sums (force_pipeline.cpp): the kernel's
// outputs, one array per quantity, turned into two 64-byte records per
// pair, so that adding one to a particle's sums (a record of the same
// shape) is two vector loads, adds and stores instead of seven of each.
//
// GCC's vector extensions: plain C++ for the compiler, lowered to AVX2 on
// this machine and to pairs of SSE2 operations on a portable build. Every
// lane is an IEEE operation of its own, so results do not depend on the
// lowering.
#pragma once

#include <cstddef>
#include <cstring>

#include "core/vec3.hpp"

namespace finepack {

// Doubles per pair in a terms record: the terms on i, then those on j.
inline constexpr std::size_t kTermDoubles = 16;

// Per particle, the sums of its pairs' terms: one record, so that adding a
// pair's terms to its partner touches one or two cache lines, not three
// (one per array). 64 bytes on a cache line: two vectors of four doubles,
// in the order of a pair's terms record (pair_terms below).
struct alignas(64) TermSums {
  Vec3 force;   // N
  Vec3 torque;  // N m
  double fn;    // sum of |Fn|, N
  double unused = 0.0;
};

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

// Per pair q, two records of two vectors each, in the order of a
// particle's sums: terms[16q ..] on i, (Fx, Fy, Fz, R_i arm_x) and
// (R_i arm_y, R_i arm_z, |Fn|, 0); terms[16q + 8 ..] on j, (-Fx, -Fy, -Fz,
// R_j arm_x) and (R_j arm_y, R_j arm_z, |Fn|, 0). Multiplied here, four
// pairs at a time, rather than per pair in the sums' scalar loop, where
// each radius had to be spread into a vector first (a third of that loop's
// instructions). The products and negations are those the sums made, so
// the bits are the same. `count` is a multiple of 4 (the kernel's padding).
inline void pair_terms(const double* fx, const double* fy, const double* fz, const double* ax,
                       const double* ay, const double* az, const double* fn, const double* ri,
                       const double* rj, std::size_t count, double* terms) {
  const Lanes4 zero{};
  for (std::size_t q = 0; q < count; q += 4) {
    const Lanes4 force_x = load_lanes(fx + q), force_y = load_lanes(fy + q),
                 force_z = load_lanes(fz + q);
    const Lanes4 arm_x = load_lanes(ax + q), arm_y = load_lanes(ay + q), arm_z = load_lanes(az + q);
    const Lanes4 normal = load_lanes(fn + q), radius_i = load_lanes(ri + q),
                 radius_j = load_lanes(rj + q);
    Lanes4 on_i_first[4], on_i_second[4], on_j_first[4], on_j_second[4];
    transpose_lanes(force_x, force_y, force_z, radius_i * arm_x, on_i_first);
    transpose_lanes(radius_i * arm_y, radius_i * arm_z, normal, zero, on_i_second);
    transpose_lanes(-force_x, -force_y, -force_z, radius_j * arm_x, on_j_first);
    transpose_lanes(radius_j * arm_y, radius_j * arm_z, normal, zero, on_j_second);
    for (std::size_t p = 0; p < 4; ++p) {
      double* const record = terms + kTermDoubles * (q + p);
      store_lanes(record, on_i_first[p]);
      store_lanes(record + 4, on_i_second[p]);
      store_lanes(record + 8, on_j_first[p]);
      store_lanes(record + 12, on_j_second[p]);
    }
  }
}

}  // namespace finepack
