// Velocity Verlet (MODEL.md section 1), split into its two half kicks and the
// drift so the force evaluation sits between them.
#pragma once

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
bool kick_drift(Particles& p, const Domain& domain, double dt, const std::vector<Vec3>& reference,
                double limit2);

}  // namespace finepack
