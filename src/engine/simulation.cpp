#include "engine/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "integrate/velocity_verlet.hpp"
#include "parallel/comm.hpp"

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
  if (partition_) {
    rebuild_share();
    return;
  }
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
  if (partition_) return advance_share(steps, overlap_limit);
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
  if (partition_) {
    // Each owned particle's terms as below; added on the root in the
    // whole run's order.
    std::vector<std::array<double, 3>> terms;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!partition_->owns(i)) continue;
      const double v2 = norm2(p.velocity[i]);
      terms.push_back({0.5 * p.mass[i] * v2, 0.5 * p.inertia[i] * norm2(p.omega[i]),
                       p.mass[i] * g * p.position[i].z});
      e.max_speed = std::max(e.max_speed, std::sqrt(v2));
    }
    const std::array<double, 3> sums = partition_->sum_in_order(terms, e.max_speed);
    e.kinetic_translational = sums[0];
    e.kinetic_rotational = sums[1];
    e.potential_gravity = sums[2];
    return e;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = norm2(p.velocity[i]);
    e.kinetic_translational += 0.5 * p.mass[i] * v2;
    e.kinetic_rotational += 0.5 * p.inertia[i] * norm2(p.omega[i]);
    e.potential_gravity += p.mass[i] * g * p.position[i].z;
    e.max_speed = std::max(e.max_speed, std::sqrt(v2));
  }
  return e;
}

double Simulation::largest_range(double max_radius, const ForceSettings& forces,
                                 const NeighborSettings& neighbor) {
  return interaction_range(max_radius, forces.reaches.reach(), neighbor.skin.max_skin);
}

Simulation::Simulation(Particles all, Domain domain, ForceSettings forces,
                       NeighborSettings neighbor, parallel::Layout layout)
    : domain_(domain),
      field_(std::move(forces)),
      neighbor_(neighbor),
      list_(field_.reach(), neighbor.skin.max_skin),
      partition_(std::make_unique<parallel::Partition>(layout, domain, parallel::rank())),
      max_radius_(all.max_radius()) {
  if (!neighbor_.sort_particles) {
    throw std::invalid_argument("a run over several processes re-orders its particles by cell");
  }
  for (Vec3& x : all.position) domain_.wrap(x);
  // The whole run's first rebuild, from the particles every process holds.
  if (neighbor_.skin.automatic) {
    double v2_max = 0.0;
    for (const Vec3& v : all.velocity) v2_max = std::max(v2_max, norm2(v));
    list_.set_skin(neighbor_.skin.choose(std::sqrt(v2_max), field_.settings().dt));
  }
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (const Vec3& x : all.position) z_lo = std::min(z_lo, x.z), z_hi = std::max(z_hi, x.z);
  if (all.size() == 0) z_lo = z_hi = 0.0;
  partition_->select(all, range());
  particles_ = std::move(all);
  ShareFrame frame;
  frame.max_radius = max_radius_;
  frame.z_lo = z_lo;
  frame.z_hi = z_hi;
  frame.owned = &partition_->owned_mutable();
  const RebuildStats r = list_.rebuild(particles_, domain_, true, &frame);
  history_lost_ += r.history_lost;
  partition_->plan_copies(particles_, list_, range());
  field_.count_rows(partition_->owned_mutable().data());
  stats_ = whole_stats(field_.compute(particles_, domain_, list_, 0.0));
}

Simulation::Simulation(Saved whole, Domain domain, ForceSettings forces, NeighborSettings neighbor,
                       parallel::Layout layout)
    : domain_(domain),
      field_(std::move(forces)),
      neighbor_(neighbor),
      list_(field_.reach(), neighbor.skin.max_skin),
      time_(static_cast<double>(whole.steps) * field_.settings().dt),
      steps_(whole.steps),
      history_lost_(whole.history_lost),
      partition_(std::make_unique<parallel::Partition>(layout, domain, parallel::rank())),
      max_radius_(whole.particles.max_radius()) {
  if (!neighbor_.sort_particles) {
    throw std::invalid_argument("a run over several processes re-orders its particles by cell");
  }
  const parallel::WholeState state{std::move(whole.particles), std::move(whole.list)};
  VerletListState share_list;
  list_.set_skin(state.list.skin);
  partition_->select_saved(state, particles_, share_list, range());
  list_.load(std::move(share_list));
  field_.count_rows(partition_->owned_mutable().data());
}

void Simulation::rebuild_share() {
  if (neighbor_.skin.automatic) {
    double v2_max = 0.0;
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      if (partition_->owns(k)) v2_max = std::max(v2_max, norm2(particles_.velocity[k]));
    }
    list_.set_skin(
        neighbor_.skin.choose(std::sqrt(parallel::max_of(v2_max)), field_.settings().dt));
  }
  ShareFrame frame = partition_->redistribute(particles_, list_, range(), max_radius_);
  const RebuildStats r = list_.rebuild(particles_, domain_, true, &frame);
  history_lost_ += parallel::sum_of(r.history_lost);
  partition_->plan_copies(particles_, list_, range());
  field_.count_rows(partition_->owned_mutable().data());
}

std::uint64_t Simulation::advance_share(std::uint64_t steps, double overlap_limit) {
  // advance()'s steps, with the copies taking their owners' motion after
  // each drift and the decisions taken over all processes. The drift of a
  // copy here is not its owner's (its forces are not all here): its
  // displacement check may say "moved" wrongly, so that check is only a
  // hint, and the owned particles' alone decide (the rare step that needs
  // it).
  const double dt = field_.settings().dt;
  const double limit2 = list_.move_limit2();
  bool hint = kick_drift(particles_, domain_, dt, list_.built_at(), limit2);
  bool rebuild = parallel::any_of(hint && partition_->moved(particles_, list_.built_at(), limit2));
  for (std::uint64_t done = 1;; ++done) {
    partition_->update_copies(particles_);
    if (rebuild) rebuild_share();
    StepEnd end;
    // A process whose own overlaps are within the limit may begin the next
    // step where another's are not: the run then fails at this step, and
    // only its failed state shows that step begun here.
    const ForceStats share =
        field_.compute_and_kick(particles_, domain_, list_, {done < steps, overlap_limit}, &end);
    time_ = static_cast<double>(++steps_) * dt;
    // One reduction per step: the largest overlap and whether the next
    // step's drift calls for a rebuild.
    const bool moved = end.began_next && end.moved &&
                       partition_->moved(particles_, list_.built_at(), list_.move_limit2());
    const auto wait_start = std::chrono::steady_clock::now();
    const std::array<double, 2> step =
        parallel::max_of({share.max_overlap_ratio, moved ? 1.0 : 0.0});
    partition_->add_wait(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count());
    if (done == steps || !(step[0] <= overlap_limit)) {
      stats_ = whole_stats(share);
      return done;
    }
    rebuild = step[1] > 0.0;
  }
}

ForceStats Simulation::whole_stats(const ForceStats& share) const {
  ForceStats s;
  // Each pair and floor contact counted where its row is owned.
  s.contacts = parallel::sum_of(share.contacts);
  s.floor_contacts = parallel::sum_of(share.floor_contacts);
  s.vdw_pairs = parallel::sum_of(share.vdw_pairs);
  s.clamped = parallel::sum_of(share.clamped);
  s.sliding = parallel::sum_of(share.sliding);
  s.max_overlap_ratio = parallel::max_of(share.max_overlap_ratio);
  return s;
}

std::optional<Simulation> Simulation::gather() const {
  if (!partition_) return std::nullopt;
  std::optional<parallel::WholeState> state = partition_->gather(particles_, list_);
  if (!state) return std::nullopt;
  Simulation whole(
      Saved{std::move(state->particles), std::move(state->list), steps_, history_lost_}, domain_,
      field_.settings(), neighbor_);
  whole.stats_ = stats_;
  return whole;
}

}  // namespace finepack
