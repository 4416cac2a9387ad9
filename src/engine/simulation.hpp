// One simulation: the particle state, its box, the neighbour list with the
// contact history, and the force field, advanced by velocity Verlet.
//
//   step():  half kick + drift -> (rebuild list if needed) -> forces + half kick
//   advance(n): n steps, each closing half kick fused with the next opening
//               half kick and drift
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "boundary/domain.hpp"
#include "engine/force_field.hpp"
#include "neighbor/skin_policy.hpp"
#include "neighbor/verlet_list.hpp"
#include "parallel/partition.hpp"
#include "state/pair_record.hpp"
#include "state/particles.hpp"

namespace finepack {

struct NeighborSettings {
  SkinPolicy skin;             // the Verlet list margin, fixed or chosen at each rebuild
  bool sort_particles = true;  // re-order by cell at each rebuild, for locality
};

struct Energy {
  double kinetic_translational = 0.0;  // J
  double kinetic_rotational = 0.0;     // J
  double potential_gravity = 0.0;      // J, sum m g z
  double max_speed = 0.0;              // m/s
  [[nodiscard]] double kinetic() const { return kinetic_translational + kinetic_rotational; }
};

// What the spheres do to one wall (the floor, or a [[walls]] entry): the
// sum over its contacts and attractions, in the one-process order.
struct WallLoad {
  Vec3 force;   // N, on the wall
  Vec3 torque;  // N m, on the wall about `origin`
  Vec3 origin;  // m, the wall's point where it is now (the floor's: 0)
  // N/m, the sum over its contacts of Hertz's dF/dxi = 3/2 F / xi, F the
  // normal force less an adhesive law's pull (a servo's gain, Servo).
  double stiffness = 0.0;
};

// A sphere that left the run below the domain's outlet (Domain::outlet_z) or
// through an open side, at the neighbour rebuild that found it there.
struct Outflow {
  double time = 0.0;  // s, of the rebuild
  std::uint32_t tag = 0;
  std::int64_t id = 0;  // the user's id
  double mass = 0.0;    // kg
  Vec3 position;        // m
  Vec3 velocity;        // m/s (the step's half-kicked velocity)
};

// A simulation holds its share of a run (parallel/partition.hpp): the whole
// run for one process (the identity partition, the default), or one
// process's column under mpirun. Every method runs the same path for both;
// the partition's operations are the identity for the whole run.
class Simulation {
 public:
  // From a whole run's particles, the same on every process, cut as
  // `layout` (default: one process holds the whole run).
  // `max_radius` (m) raises the run's largest radius above the particles'
  // (spheres to be added later: a pour).
  Simulation(Particles particles, Domain domain, ForceSettings forces, NeighborSettings neighbor,
             parallel::Layout layout = {}, double max_radius = 0.0);

  // Continues a saved run: the state as it was after `steps` steps, forces
  // and neighbour list included (no rebuild, no force evaluation); a whole
  // saved state, written by any number of processes, cut as `layout`.
  struct Saved {
    Particles particles;
    VerletListState list;
    std::uint64_t steps = 0;
    std::size_t history_lost = 0;
    std::vector<ServoState> servos;   // per wall after the floor (empty: none moved yet)
    std::uint64_t outflow_count = 0;  // spheres that left (outlet, open sides)
    double outflow_mass = 0.0;        // kg, their mass
    double max_radius = 0.0;          // m, of the run, left ones included (0: the particles')
    double dt = 0.0;                  // s, the run's time step (0: the case's)
    // Per tag, the periodic crossings along x and y (empty: none counted).
    std::vector<std::array<std::int32_t, 2>> images;
    std::vector<Drive> drives;   // per wall after the floor (empty: none driven)
    std::uint32_t next_tag = 0;  // the next added sphere's (0: after the particles' and images')
  };
  Simulation(Saved saved, Domain domain, ForceSettings forces, NeighborSettings neighbor,
             parallel::Layout layout = {});
  // The same, by reference to this simulation's state (for checkpoints).
  struct SavedView {
    const Particles& particles;
    VerletListView list;
    std::uint64_t steps;
    std::size_t history_lost;
    std::vector<ServoState> servos;
    std::uint64_t outflow_count;
    double outflow_mass;
    double max_radius;
    double dt;
    const std::vector<std::array<std::int32_t, 2>>& images;
    std::vector<Drive> drives;
    std::uint32_t next_tag;
  };
  [[nodiscard]] SavedView saved_view() const {
    return {particles_,    list_.view(), steps_, history_lost_, servo_states(), outflow_count_,
            outflow_mass_, max_radius_,  dt(),   images_,       drives(),       next_tag_};
  }
  // Per wall after the floor, where its servo is (a wall without one: zeros).
  [[nodiscard]] std::vector<ServoState> servo_states() const;
  // Per wall after the floor, how it is driven (drive_wall; zeros: not).
  [[nodiscard]] std::vector<Drive> drives() const;
  // Wall w (of the [[walls]], 0 the first) moves at `velocity` (m/s)
  // besides its case's motions from now on, from where it is; the forces
  // of the current state are evaluated again.
  void drive_wall(std::size_t w, const Vec3& velocity);

  // The share's partition (the identity for a whole run).
  [[nodiscard]] const parallel::Partition& partition() const { return partition_; }
  // The whole run as one process's simulation: this one for a whole run;
  // for a share, its gathered state in `gathered`, on the root (null
  // elsewhere). Collective for a share.
  [[nodiscard]] const Simulation* whole(std::optional<Simulation>& gathered) const;
  [[nodiscard]] Simulation* whole(std::optional<Simulation>& gathered) {
    return const_cast<Simulation*>(std::as_const(*this).whole(gathered));
  }
  // The largest interaction range of a pair, 2 R_max + reach + the largest
  // skin, with `max_radius` of all the particles (the columns' narrowest
  // side, parallel::choose_layout).
  [[nodiscard]] static double largest_range(double max_radius, const ForceSettings& forces,
                                            const NeighborSettings& neighbor);

  // Advances one time step.
  void step() { advance(1); }

  // Advances `steps` steps, or fewer when a step ends with an overlap ratio
  // above `overlap_limit` (the run's health check then sees the failing
  // step). Returns the steps done. A wall with a servo takes its new speed
  // after each step its interval ends on (update_servos). Nothing reads the state between these
  // steps, so each step's closing pass also begins the next one: one sweep
  // over the particles per step instead of two, with the same arithmetic
  // in the same order, so the result is bit-identical with step() called
  // `steps` times (a test checks it).
  std::uint64_t advance(std::uint64_t steps,
                        double overlap_limit = std::numeric_limits<double>::infinity());

  // Calls `visit` with each interacting pair of the current state, evaluated
  // without advancing the contact history and leaving the trajectory
  // untouched; the same pairs in the same order every time it is called on
  // the same state, so an analysis can take two passes over them.
  void for_each_pair(const PairVisitor& visit);
  // Gives the stepping path's scratch back (the sums and kick factors, 72 B
  // per particle) when the outputs come next; a later step allocates it
  // again, with the same results.
  void release_stepping_scratch() { field_.release_stepping_scratch(); }
  // The same pairs collected in a table (tests and small runs; the outputs
  // of a run stream them instead).
  [[nodiscard]] std::vector<PairRecord> pair_records();

  // Deterministic energy sums (fixed order: the one-process run's); the
  // whole run's, collective for a share.
  [[nodiscard]] Energy energy() const;
  // Per wall, the floor first: the load of the current state (collective
  // for a share; the wall terms of for_each_pair, summed in the one-process
  // order, so the same in any layout).
  [[nodiscard]] std::vector<WallLoad> wall_loads();

  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] Particles& particles_mutable() { return particles_; }
  [[nodiscard]] const Domain& domain() const { return domain_; }
  [[nodiscard]] const VerletList& neighbors() const { return list_; }
  [[nodiscard]] VerletList& neighbors_mutable() { return list_; }
  [[nodiscard]] const ForceStats& last_stats() const { return stats_; }
  [[nodiscard]] const ForceSettings& force_settings() const { return field_.settings(); }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::uint64_t steps() const { return steps_; }
  [[nodiscard]] double dt() const { return field_.settings().dt; }
  [[nodiscard]] std::size_t rebuilds() const { return list_.builds(); }
  [[nodiscard]] std::size_t history_lost() const { return history_lost_; }

  // New force settings from now on (a live edit, setup::live_forces): the
  // same time step and walls; a new reach rebuilds the neighbour list, every
  // pair still in range keeping its history; the forces of the current
  // state are evaluated again under them (no history advances). Throws
  // std::invalid_argument where the run's processes' columns are narrower
  // than the new interaction range. Collective for a share.
  void change_forces(ForceSettings forces);

  // A force and torque on each sphere at every step from now on (N, N m),
  // by slot (the rows of particles(), which carry them through re-orders);
  // empty arrays take them off. The forces of the current state are
  // evaluated again with them. A whole run's only (std::invalid_argument
  // for a share, or arrays of another length).
  void set_external(std::vector<Vec3> force, std::vector<Vec3> torque);

  // Per slot, how many times its sphere has crossed the periodic faces
  // since the start, along x and y (+1 for each crossing toward +x): the
  // unwrapped position is position + (ix lx, iy ly, 0). A whole run's only
  // (empty for a share); counted at each rebuild, when no sphere has moved
  // more than half the skin since the last, and up to now here.
  [[nodiscard]] std::vector<std::array<std::int32_t, 2>> image_counts() const;

  // Live changes of the spheres, a whole run's (std::invalid_argument for a
  // share): each rebuilds the neighbour list now, every pair still in range
  // keeping its history, and evaluates the forces again. The spheres whose
  // `gone` (per slot) is nonzero leave (not as outflow). `more` joins with
  // tags after every tag the run has had, its ids and materials as given,
  // no history; its radii must not exceed the run's largest (which sets the
  // neighbour grid). `move` puts the spheres of `slots` at `to` (wrapped
  // into the box; their crossing counts kept); `resize` gives them new
  // radii, masses and moments of inertia from their densities as they were.
  void remove(const std::vector<std::uint8_t>& gone);
  void add(const Particles& more) {
    whole_only("adding spheres");
    insert(more);
  }
  // add() for a share too (collective): every process is given the same
  // spheres and keeps those in its column. The pour's way in.
  void insert(const Particles& more);
  // The tag the next added sphere takes: one past every tag the run has had.
  [[nodiscard]] std::uint32_t next_tag() const { return next_tag_; }
  // The run's largest radius (m), which sets its neighbour grid: no sphere
  // added may exceed it.
  [[nodiscard]] double max_radius() const { return max_radius_; }
  // The centres and radii of the run's spheres within `half` (m, along
  // each axis) of `centre`, across the periodic sides, on the root in the
  // order of their tags (empty elsewhere). Collective for a share.
  struct Sphere {
    Vec3 position;
    double radius;
  };
  [[nodiscard]] std::vector<Sphere> spheres_near(const Vec3& centre, const Vec3& half) const;
  void move(const std::vector<std::uint32_t>& slots, const std::vector<Vec3>& to);
  void resize(const std::vector<std::uint32_t>& slots, const std::vector<double>& radii);

  // Forces a neighbour rebuild now (tests use it to check history survival).
  void rebuild_neighbors() { rebuild_neighbors(time_); }

  // The spheres that left (outlet, open sides) since the last call, on the root
  // (empty elsewhere), in the order of their times and tags; collective
  // for a share. The counts below include them.
  [[nodiscard]] std::vector<Outflow> take_outflow();
  // The spheres that have left since the start, and their
  // mass (kg), as of the last take_outflow().
  [[nodiscard]] std::uint64_t outflow_count() const { return outflow_count_; }
  [[nodiscard]] double outflow_mass() const { return outflow_mass_; }

 private:
  // The share's statistics of the step just taken, as a whole run's.
  [[nodiscard]] ForceStats whole_stats(const ForceStats& share) const;
  [[nodiscard]] double range() const {
    return interaction_range(max_radius_, list_.reach(), list_.skin());
  }
  // The rebuild, the positions being those of time t (s): spheres below
  // the outlet leave first, and those `removed` (per slot) with them. With
  // `count`, the periodic crossings since the last rebuild are counted
  // first (not after a live change has moved spheres: move() counts them
  // before it moves).
  void rebuild_neighbors(double t, const std::vector<std::uint8_t>* removed = nullptr,
                         bool count = true);
  // Refuses a live change of the spheres in a share.
  void whole_only(const char* what) const;
  // Adds to `images` (per tag) the crossings since the last rebuild.
  void count_crossings(std::vector<std::array<std::int32_t, 2>>& images) const;
  // The forces of the current state evaluated again (after an edit),
  // advancing no history. Collective for a share.
  void evaluate_again();
  // advance() between servo updates.
  std::uint64_t advance_stretch(std::uint64_t steps, double overlap_limit);
  // The steps from now to the next servo update (0: no servo).
  [[nodiscard]] std::uint64_t steps_to_servo_update() const;
  // Each servo whose interval ends at this step: its speed from the load
  // of the current state (collective for a share).
  void update_servos();

  Particles particles_;
  Domain domain_;
  ForceField field_;
  NeighborSettings neighbor_;
  VerletList list_;
  ForceStats stats_;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::size_t history_lost_ = 0;
  parallel::Partition partition_;
  double max_radius_ = 0.0;  // m, of all the particles of the run
  // Per wall after the floor, the steps between its servo's updates (0:
  // no servo).
  std::vector<std::uint64_t> servo_every_;
  std::vector<Outflow> outflow_;  // this share's, since take_outflow()
  std::uint64_t outflow_count_ = 0;
  double outflow_mass_ = 0.0;  // kg
  // Per tag, the periodic crossings counted up to the last rebuild (whole
  // runs; image_counts()), of every tag the run has had: its size is the
  // next added sphere's tag.
  std::vector<std::array<std::int32_t, 2>> images_;
  std::uint32_t next_tag_ = 0;  // the next added sphere's tag, on every process
};

}  // namespace finepack
