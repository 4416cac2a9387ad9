// Viscoelastic Hertz normal force, docs/PHYSICS.md section 2 (paper eq. 5):
//   Fn = E sqrt(R xi) ((2/3) xi - gamma v_n)
// a signed magnitude along n (positive pushes i away from j), clamped at zero.
#pragma once

#include <cmath>

namespace finepack::laws {

// The one test of contact, for sphere pairs and the floor alike: the
// surfaces overlap (overlap = R_i + R_j - r, or R - z at the floor).
inline bool touching(double overlap) { return overlap > 0.0; }

// modulus: E = Y/(1-sigma^2); r_eff: R; overlap: xi_n >= 0 (0 gives 0);
// vn: v_ij . n_ij (negative while approaching); gamma: damping time (0
// switches it off). Unclamped: negative where damping outweighs elasticity.
inline double hertz_force(double modulus, double r_eff, double overlap, double vn, double gamma) {
  return modulus * std::sqrt(r_eff * overlap) * ((2.0 / 3.0) * overlap - gamma * vn);
}

// [choice] The contact force never pulls (docs/PHYSICS.md section 2).
inline double clamp_repulsive(double force) { return force > 0.0 ? force : 0.0; }

struct NormalForce {
  double magnitude = 0.0;  // N, >= 0 after the clamp
  bool clamped = false;    // damping would have made the contact attractive
};

inline NormalForce hertz_normal(double modulus, double r_eff, double overlap, double vn,
                                double gamma) {
  const double raw = hertz_force(modulus, r_eff, overlap, vn, gamma);
  return {clamp_repulsive(raw), raw < 0.0};
}

// Normal contact stiffness dFn/dxi of the elastic part: E sqrt(R xi).
inline double hertz_stiffness(double modulus, double r_eff, double overlap) {
  return modulus * std::sqrt(r_eff * overlap);
}

// Elastic energy stored at overlap xi: (4/15) E sqrt(R) xi^{5/2}.
inline double hertz_energy(double modulus, double r_eff, double overlap) {
  return (4.0 / 15.0) * modulus * std::sqrt(r_eff * overlap) * overlap * overlap;
}

}  // namespace finepack::laws
