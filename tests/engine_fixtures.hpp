// Small hand-made systems shared by the engine tests.
#pragma once

#include <cstdint>

#include "boundary/domain.hpp"
#include "core/random.hpp"
#include "engine/simulation.hpp"
#include "state/particles.hpp"

namespace finepack::testing {

// A loose gas of spheres with random sizes, velocities and spins in a box,
// placed on a jittered lattice so that nothing overlaps at the start.
inline Particles random_gas(int nx, int ny, int nz, double spacing, double r_lo, double r_hi,
                            double speed, std::uint64_t seed) {
  Particles p;
  CounterRng rng(seed, 99);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = r_lo + (r_hi - r_lo) * rng.uniform01();
        const Vec3 x{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
        auto u = [&] { return speed * (2.0 * rng.uniform01() - 1.0); };
        const Vec3 v{u(), u(), u()};
        const Vec3 w{u() / r, u() / r, u() / r};
        p.add(r, 2500.0, x, v, w);
      }
  return p;
}

inline ForceSettings paper_forces(double dt) {
  ForceSettings f;
  f.dt = dt;
  f.reaches.cutoff = 4e-7;
  return f;
}

inline Vec3 total_momentum(const Particles& p) {
  Vec3 m{};
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[i];
  return m;
}

}  // namespace finepack::testing
