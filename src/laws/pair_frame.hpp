// The frame of a sphere pair that every contact law reads: the unit normal,
// the overlap, the effective radius and the reciprocal of the stored
// tangential displacement's squared length, with one division for all the
// reciprocals. Shared by every path that evaluates a pair, so that they
// agree bit for bit. Over lanes L (core/lanes.hpp).
#pragma once

#include "core/lanes.hpp"

namespace finepack::laws {

// 1/r, 1/(r (R_i + R_j)) and 1/|xi|^2 (1 where xi = 0) for centre
// distance r, touch = R_i + R_j and old2 = |xi|^2, from one division.
template <class L>
struct PairReciprocals {
  L inv_r, inv_r_touch, inv_old2;
};
template <class L>
inline PairReciprocals<L> pair_reciprocals(L r, L touch, L old2) {
  const L old2_safe = lanes::select(lanes::less(L{}, old2), old2, lanes::broadcast(1.0, old2));
  const L inv_all = 1.0 / (r * touch * old2_safe);
  const L inv_r_touch = old2_safe * inv_all;
  return {touch * inv_r_touch, inv_r_touch, r * touch * inv_all};
}

// R* = R_i R_j / (R_i + R_j), from pair_reciprocals' 1/(r (R_i + R_j)).
template <class L>
inline L effective_radius(L ri, L rj, L r, L inv_r_touch) {
  return ri * rj * r * inv_r_touch;
}

}  // namespace finepack::laws
