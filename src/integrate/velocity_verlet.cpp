#include "integrate/velocity_verlet.hpp"

namespace finepack {

void half_kick(Particles& p, double dt) {
  const long long n = static_cast<long long>(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    p.velocity[i] += p.force[i] * (h / p.mass[i]);
    p.omega[i] += p.torque[i] * (h / p.inertia[i]);
  }
}

void drift(Particles& p, const Domain& domain, double dt) {
  const long long n = static_cast<long long>(p.size());
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    p.position[i] += p.velocity[i] * dt;
    domain.wrap(p.position[i]);
  }
}

bool kick_drift(Particles& p, const Domain& domain, double dt, std::span<const Vec3> reference,
                double limit2) {
  if (reference.size() != p.size()) {  // no build yet: rebuild regardless
    half_kick(p, dt);
    drift(p, domain, dt);
    return true;
  }
  const long long n = static_cast<long long>(p.size());
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(|| : moved)
  for (long long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    Vec3 x = p.position[i], v = p.velocity[i], w = p.omega[i];
    moved = kick_drift_one(x, v, w, p.force[i], p.torque[i], 0.5 * dt / p.mass[i],
                           0.5 * dt / p.inertia[i], dt, domain, reference[i], limit2) ||
            moved;
    p.position[i] = x;
    p.velocity[i] = v;
    p.omega[i] = w;
  }
  return moved;
}

}  // namespace finepack
