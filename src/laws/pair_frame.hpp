// The frame of a sphere pair that every contact law reads: the unit normal,
// the overlap, the effective radius and the reciprocal of the stored
// tangential displacement's squared length, with one division for all the
// reciprocals. Shared by every path that evaluates a pair, so that they
// agree bit for bit.
#pragma once

namespace finepack::laws {

// 1/r, 1/(r (R_i + R_j)) and 1/|xi|^2 (1 where xi = 0) for centre
// distance r, touch = R_i + R_j and old2 = |xi|^2, from one division.
struct PairReciprocals {
  double inv_r, inv_r_touch, inv_old2;
};
inline PairReciprocals pair_reciprocals(double r, double touch, double old2) {
  const double old2_safe = old2 > 0.0 ? old2 : 1.0;
  const double inv_all = 1.0 / (r * touch * old2_safe);
  const double inv_r_touch = old2_safe * inv_all;
  return {touch * inv_r_touch, inv_r_touch, r * touch * inv_all};
}

// R* = R_i R_j / (R_i + R_j), from pair_reciprocals' 1/(r (R_i + R_j)).
inline double effective_radius(double ri, double rj, double r, double inv_r_touch) {
  return ri * rj * r * inv_r_touch;
}

}  // namespace finepack::laws
