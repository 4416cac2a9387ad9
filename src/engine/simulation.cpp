#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "integrate/velocity_verlet.hpp"

namespace finepack {

Simulation::Simulation(Particles particles, Domain domain, ForceSettings forces,
                       NeighborSettings neighbor)
    : particles_(std::move(particles)),
      domain_(domain),
      field_(std::move(forces)),
      neighbor_(neighbor),
      list_(field_.reach(), neighbor.skin.max_skin) {
  for (Vec3& x : particles_.position) domain_.wrap(x);
  rebuild_neighbors();
  stats_ = field_.compute(particles_, domain_, list_, 0.0);
}

Simulation::Simulation(Saved saved, Domain domain, ForceSettings forces, NeighborSettings neighbor)
    : particles_(std::move(saved.particles)),
      domain_(domain),
      field_(std::move(forces)),
      neighbor_(neighbor),
      list_(field_.reach(), neighbor.skin.max_skin),
      time_(static_cast<double>(saved.steps) * field_.settings().dt),
      steps_(saved.steps),
      history_lost_(saved.history_lost) {
  list_.load(std::move(saved.list));
}

void Simulation::rebuild_neighbors() {
  if (neighbor_.skin.automatic) {
    double v2_max = 0.0;
    for (const Vec3& v : particles_.velocity) v2_max = std::max(v2_max, norm2(v));
    list_.set_skin(neighbor_.skin.choose(std::sqrt(v2_max), field_.settings().dt));
  }
  const RebuildStats r = list_.rebuild(particles_, domain_, neighbor_.sort_particles);
  history_lost_ += r.history_lost;
}

std::uint64_t Simulation::advance(std::uint64_t steps, double overlap_limit) {
  if (steps == 0) return 0;
  const double dt = field_.settings().dt;
  // half kick + drift (+ the list's displacement check), forces, half kick:
  // kick_drift does what half_kick and drift do, bit for bit; compute_and_kick
  // gives compute's forces to rounding, then the half kick and, while steps
  // remain, the next step's kick_drift.
  bool rebuild = kick_drift(particles_, domain_, dt, list_.built_at(), list_.move_limit2());
  for (std::uint64_t done = 1;; ++done) {
    if (rebuild) rebuild_neighbors();
    StepEnd end;
    stats_ =
        field_.compute_and_kick(particles_, domain_, list_, {done < steps, overlap_limit}, &end);
    time_ = static_cast<double>(++steps_) * dt;
    if (!end.began_next) return done;
    rebuild = end.moved;
  }
}

void Simulation::for_each_pair(const PairVisitor& visit) {
  // The stepping scratch is not needed until the next step: its memory goes
  // to the outputs (the run's peak at a million spheres).
  field_.release_stepping_scratch();
  field_.compute(particles_, domain_, list_, 0.0, &visit);  // changes no state
}

std::vector<PairRecord> Simulation::pair_records() {
  std::vector<PairRecord> records;
  for_each_pair([&records](const PairRecord& r) { records.push_back(r); });
  return records;
}

Energy Simulation::energy() const {
  Energy e;
  const double g = field_.settings().laws.gravity ? field_.settings().gravity : 0.0;
  const Particles& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = norm2(p.velocity[i]);
    e.kinetic_translational += 0.5 * p.mass[i] * v2;
    e.kinetic_rotational += 0.5 * p.inertia[i] * norm2(p.omega[i]);
    e.potential_gravity += p.mass[i] * g * p.position[i].z;
    e.max_speed = std::max(e.max_speed, std::sqrt(v2));
  }
  return e;
}

}  // namespace finepack
