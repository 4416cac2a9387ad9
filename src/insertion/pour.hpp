// Insertion over time (docs/PHYSICS.md section 7, "Pouring"): a pool of
// spheres drawn once from the case's size distribution and materials, in a
// random order, placed in batches at a rate inside a region, each at a
// random place where it overlaps no sphere, wall or floor.
//
// The same batches for any thread and process count: the pool and every
// trial place are counter-based draws of (seed, sphere, batch, attempt),
// and the root decides every place from the spheres near the region (every
// process's, gathered) and sends the placed spheres to all.
#pragma once

#include <cstdint>
#include <vector>

#include "boundary/region.hpp"
#include "core/vec3.hpp"
#include "engine/simulation.hpp"

namespace finepack {

struct PourPlan {
  Region region;
  double start = 0.0;     // s
  double stop = 0.0;      // s: no batch from then on
  double interval = 0.0;  // s, between batches
  // The spheres due by a time: rate per second, or by mass (mass_rate kg/s).
  double rate = 0.0;       // 1/s
  double mass_rate = 0.0;  // kg/s
  Vec3 velocity;           // m/s, each sphere's when placed
  std::uint64_t seed = 0;
  std::int64_t first_id = 0;  // the first poured sphere's id; the next ones' follow
  // The pool in the order of pouring.
  std::vector<double> radius;  // m
  std::vector<std::uint16_t> material;
  std::vector<double> density;  // kg/m^3, per sphere
  bool floor = false;           // the floor at z = 0 bounds the places too

  // Batch k's time (s).
  [[nodiscard]] double batch_time(std::uint64_t k) const {
    return start + static_cast<double>(k) * interval;
  }
  // Whether batch k is made (its time before stop).
  [[nodiscard]] bool has_batch(std::uint64_t k) const { return batch_time(k) < stop; }
  // How many spheres of the pool are due by batch k: those of the rate up
  // to the end of its interval, at most the pool.
  [[nodiscard]] std::uint64_t due_by(std::uint64_t k) const;
};

// Where a pour stands (checkpoints keep it).
struct PourState {
  std::uint64_t batches = 0;  // made so far
  std::uint64_t next = 0;     // the pool's first sphere not yet placed
  double mass_in = 0.0;       // kg placed so far
};

// The tries a sphere gets in a batch before it and the rest of the batch
// wait for the next: random sequential addition jams near a solid fraction
// of 0.38, and a region filled past a third refuses most places.
inline constexpr int kPourAttempts = 200;

// Makes batch state.batches in `sim` (collective): places the due spheres
// in order until one finds no place, adds them (Simulation::insert) and
// advances `state`. Returns the number placed.
std::size_t pour_batch(Simulation& sim, const PourPlan& plan, PourState& state);

}  // namespace finepack
