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

// Three materials that differ in every constant a part reads: the paper's,
// a stiffer, denser, more attracting one (the spheres of odd tag) and a
// third for the floor only, with a pair table for the first two's
// friction. For the tests of runs of several materials.
// A material unlike the paper's in every constant: denser, stiffer, more
// attracting, less frictional.
inline laws::Material dense_material() {
  laws::Material m;
  m.density = 7800.0;
  m.youngs_modulus = 3e7;
  m.poisson_ratio = 0.27;
  m.damping = 2e-6;
  m.friction = 0.2;
  m.rolling_friction = 0.004;
  m.hamaker = 1.5e-19;
  m.min_separation = 1e-9;
  m.work_of_adhesion = 0.1;
  return m;
}

inline void use_three_materials(ForceSettings& f, Particles& p) {
  const laws::Material second = dense_material();
  laws::Material floor = second;
  floor.youngs_modulus = 5e7;
  floor.friction = 0.5;
  floor.rolling_friction = 0.02;
  f.materials.names = {"paper", "dense", "plate"};
  f.materials.materials = {f.material(), second, floor};
  f.materials.pair_table = {{0, 1, {0.25, std::nullopt, std::nullopt}}};
  f.materials.floor = 2;
  f.materials.sphere_materials = {0, 1};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.material[i] = static_cast<std::uint16_t>(p.tag[i] % 2);
    if (p.material[i] == 1) {
      p.mass[i] *= second.density / 2500.0;
      p.inertia[i] *= second.density / 2500.0;
    }
  }
}

inline Vec3 total_momentum(const Particles& p) {
  Vec3 m{};
  for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[i];
  return m;
}

}  // namespace finepack::testing
