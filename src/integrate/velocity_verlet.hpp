// Velocity Verlet (docs/PHYSICS.md section 1), split into its two half kicks and the
// drift so the force evaluation sits between them.
#pragma once

#include <span>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

// v += dt/2 F/m and w += dt/2 T/I for every particle.
void half_kick(Particles& p, double dt);

// x += dt v, then periodic wrap in x and y.
void drift(Particles& p, const Domain& domain, double dt);

// The opening half kick and the drift in one pass over the particles, which
// also reports whether any particle has moved more than sqrt(limit2) from
// `reference` (its position at the last neighbour build). The stepping loop
// uses this; the closing half kick is fused into the force gather.
bool kick_drift(Particles& p, const Domain& domain, double dt, std::span<const Vec3> reference,
                double limit2);

// kick_drift for one particle, on its state held in locals (x, v, w) with
// force f and torque t: the one arithmetic both the separate pass and the
// force gather's fused form (ForceField::compute_and_kick beginning the next
// step) use, so the two give the same bits. kick_v and kick_w are dt/2 over
// the mass and over the moment of inertia. Returns "moved". Locals, not the
// arrays: writing a position one component at a time (the wrap) and reading
// it back whole stalls the store forwarding.
inline bool kick_drift_one(Vec3& x, Vec3& v, Vec3& w, const Vec3& f, const Vec3& t, double kick_v,
                           double kick_w, double dt, const Domain& domain, const Vec3& reference,
                           double limit2) {
  v += f * kick_v;
  w += t * kick_w;
  x += v * dt;
  domain.wrap(x);
  return norm2(domain.minimum_image(x - reference)) > limit2;
}

}  // namespace finepack
