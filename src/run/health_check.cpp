#include "run/health_check.hpp"

#include <fmt/format.h>

#include <cmath>

namespace finepack {
namespace {

std::string cause(const HealthLimits& l) {
  if (l.dt > l.safe_dt) {
    return fmt::format(
        "the time step {:.3g} s is above the safe {:.3g} s: use run.dt = \"auto\" or a smaller dt",
        l.dt, l.safe_dt);
  }
  return fmt::format(
      "the time step {:.3g} s may be too large for this size ratio or impact speed "
      "(try half of it), or the contact stiffness too low for the load",
      l.dt);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

std::optional<std::string> check_overlap(Simulation& sim, const HealthLimits& limits) {
  if (sim.last_stats().max_overlap_ratio <= limits.max_overlap_fraction) return std::nullopt;
  // Rare path: find the worst contact to name it.
  const Particles& p = sim.particles();
  PairRecord worst;
  double worst_ratio = -1.0;
  sim.for_each_pair([&](const PairRecord& r) {
    const double rmin = r.with_wall() ? p.radius[r.i] : std::min(p.radius[r.i], p.radius[r.j]);
    if (r.overlap / rmin > worst_ratio) {
      worst_ratio = r.overlap / rmin;
      worst = r;
    }
  });
  const std::string partner = !worst.with_wall() ? fmt::format("particle {}", p.user_id[worst.j])
                              : worst.wall_index() == 0
                                  ? std::string("the floor")
                                  : fmt::format("wall {} of [[walls]]", worst.wall_index());
  return fmt::format(
      "step {} (t = {:.6g} s): particle {} and {} overlap by {:.3g} m, {:.1f}% of the "
      "smaller radius (limit {:.1f}%, run.max_overlap_fraction); likely cause: {}",
      sim.steps(), sim.time(), p.user_id[worst.i], partner, worst.overlap, 100 * worst_ratio,
      100 * limits.max_overlap_fraction, cause(limits));
}

std::optional<std::string> check_state(const Simulation& sim, const Energy& e,
                                       const HealthLimits& limits) {
  const Particles& p = sim.particles();
  if (!std::isfinite(e.kinetic()) || !std::isfinite(e.potential_gravity)) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!finite(p.position[i]) || !finite(p.velocity[i]) || !finite(p.omega[i])) {
        return fmt::format(
            "step {} (t = {:.6g} s): particle {} has a non-finite position, velocity or "
            "spin; likely cause: {}",
            sim.steps(), sim.time(), p.user_id[i], cause(limits));
      }
    }
    return fmt::format("step {}: the energy is not finite", sim.steps());
  }
  if (limits.max_speed > 0.0 && e.max_speed > limits.max_speed) {
    std::size_t fastest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (norm(p.velocity[i]) > norm(p.velocity[fastest])) fastest = i;
    return fmt::format(
        "step {} (t = {:.6g} s): particle {} moves at {:.3g} m/s, above {:.3g} m/s, ten "
        "times what the initial speeds, the fall and the vdW pull can give; likely cause: {}",
        sim.steps(), sim.time(), p.user_id[fastest], e.max_speed, limits.max_speed, cause(limits));
  }
  return std::nullopt;
}

}  // namespace finepack
