// One process's share of a run decomposed over several (mpirun): the box's
// periodic x-y plane is cut into px x py columns of equal size, one per
// process. A process owns the particles in its column at the last
// neighbour rebuild and holds copies of every particle within the
// interaction range of the column (2 R_max + reach + skin), which its
// owners send it each step.
//
// Same bits for any number of processes: every process bins its particles
// in the whole run's cell grid (the grid's height and cell size from
// reductions over all particles), so its slots are in the order they have
// in a one-process run (cell, then tag), and a particle's pair terms are
// added in the same order. Rebuild decisions, the skin and the list's range
// come from exact reductions (or, max); sums of doubles (the energies) are
// gathered and added on the root in the one-process order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"
#include "neighbor/verlet_list.hpp"
#include "state/particles.hpp"

namespace finepack::parallel {

// How the box is cut: px columns along x and py along y, process
// r = iy * px + ix holding [ix lx/px, (ix+1) lx/px) x [iy ly/py, (iy+1) ly/py).
struct Layout {
  int px = 1, py = 1;
  double lx = 0.0, ly = 0.0;  // m

  [[nodiscard]] int processes() const { return px * py; }
  [[nodiscard]] int owner(const Vec3& x) const;
  // Whether x lies within `range` of process r's column, across the
  // periodic faces.
  [[nodiscard]] bool near(int r, const Vec3& x, double range) const;
};

// The cut of `processes` columns whose narrowest side is widest; throws
// std::invalid_argument, naming the most processes the box allows, when a
// column would be narrower than `range` (a particle's partners would then
// lie beyond the neighbouring columns).
Layout choose_layout(int processes, const Domain& domain, double range);

// What a process's share cost, for the summary: its particles, and the
// wall time it spent exchanging particles (the copies' motion each step,
// migration at rebuilds) and at the per-step reduction, where a process
// that finished its step early waits for the slowest.
struct ShareCost {
  std::uint64_t owned = 0, copies = 0;
  double exchange_s = 0.0, wait_s = 0.0;  // s
  std::uint64_t bytes_per_step = 0;       // B, sent by the copies' exchange
  // B, the process's resident memory at the end of the stepping, and its
  // peak so far (set-up included); filled by the run, not the partition.
  std::uint64_t resident_bytes = 0, peak_bytes = 0;
};

// A whole run's state gathered on the root, in the one-process order.
struct WholeState {
  Particles particles;
  VerletListState list;
};

// A process's share of a run; a layout of one column (a run without
// mpirun, or of one process) is the identity partition, the whole run,
// whose every operation below is the one-process run's: it owns every
// particle, holds no copies and exchanges nothing.
class Partition {
 public:
  Partition(Layout layout, const Domain& domain, int rank);

  [[nodiscard]] const Layout& layout() const { return layout_; }
  // The identity partition: this process holds the whole run.
  [[nodiscard]] bool whole() const { return layout_.processes() == 1; }
  [[nodiscard]] bool owns(std::size_t slot) const { return whole() || owned_[slot] != 0; }
  // Per slot, whether its pairs count in the statistics: null for the
  // whole run (all of them), else the owned flags.
  [[nodiscard]] const std::uint8_t* counted_rows() const {
    return whole() ? nullptr : owned_.data();
  }
  // Per slot, 1 where the slot is owned (0: a copy).
  [[nodiscard]] const std::vector<std::uint8_t>& owned() const { return owned_; }
  // Per slot, whether owned (a list rebuild re-orders it with the slots).
  [[nodiscard]] std::vector<std::uint8_t>& owned_mutable() { return owned_; }
  [[nodiscard]] std::size_t owned_count() const;
  [[nodiscard]] std::size_t copy_count() const {
    return whole() ? 0 : owned_.size() - owned_count();
  }

  // Makes a whole run's particles (every process holds them all at the
  // start) this process's share: the owned ones and copies of those within
  // `range`, in their order. In place, so that the start holds the whole
  // state and the share no longer than one array at a time.
  void select(Particles& all, double range);
  // The share of a whole saved state (a checkpoint, by any number of
  // processes): particles as select() by their positions at the list's
  // last build, and the list's rows restricted to them (the whole run's:
  // the state itself, moved).
  void select_saved(WholeState&& whole, Particles& particles, VerletListState& list, double range);

  // The frame of the first rebuild of a share made by select(): the whole
  // run's largest radius and height, the owned flags (none for the whole
  // run, whose list finds them itself).
  [[nodiscard]] std::optional<ShareFrame> first_frame(double max_radius, double z_lo, double z_hi);

  // At a rebuild, before the list's: owned particles that left the column
  // go to their new owner with their floor histories and contacts, copies
  // are dropped and made anew from the neighbours' particles within
  // `range`. Owned particles whose `gone` (per slot; null: none) is
  // nonzero leave the run. Returns what the list's rebuild needs
  // (ShareFrame; none for the whole run, which drops its own).
  std::optional<ShareFrame> redistribute(Particles& particles, VerletList& list, double range,
                                         double max_radius,
                                         const std::vector<std::uint8_t>* gone = nullptr);
  // After the list's rebuild: the order key of each slot and which slots
  // go to which process each step.
  void plan_copies(const Particles& particles, const VerletList& list, double range);
  // Each step, after the drift: copies take their owners' positions,
  // velocities and angular velocities.
  void update_copies(Particles& particles);

  // Whether an owned particle here moved more than sqrt(limit2) since the
  // last build, given this process's hint from the drift (the one-process
  // run's check, kick_drift): a copy's drift is not its owner's, so a
  // share checks its owned particles when the hint says so. The whole
  // run's is the hint.
  [[nodiscard]] bool moved_here(bool hint, const Particles& particles,
                                const HotArray<Vec3>& built_at, double limit2) const;
  // Per owned particle, in slot order: its place in the one-process order
  // since the last rebuild.
  [[nodiscard]] std::uint64_t order_key(std::size_t slot) const { return key_[slot]; }

  // Sums per owned particle terms (in slot order of the owned particles)
  // over all processes in the one-process order, and `max` over all:
  // collective, every process gets the results.
  [[nodiscard]] std::array<double, 3> sum_in_order(const std::vector<std::array<double, 3>>& terms,
                                                   double& max) const;

  // This process's cost so far; `wait_s` is added by the caller, which
  // times the reductions.
  [[nodiscard]] ShareCost cost() const;
  void add_wait(double seconds) { wait_s_ += seconds; }

  // Gathers the whole state on the root (empty elsewhere): collective.
  [[nodiscard]] std::optional<WholeState> gather(const Particles& particles,
                                                 const VerletList& list) const;

 private:
  void plan_exchange(const Particles& particles, const HotArray<Vec3>& built_at, double range);

  Layout layout_;
  Domain domain_;
  int rank_;
  std::vector<std::uint8_t> owned_;  // per slot (empty for the whole run)
  std::size_t held_ = 0;             // the particles selected (the whole run's count)
  std::vector<std::uint64_t> key_;
  // Per process: the owned slots it holds copies of (in slot order), and
  // the copy slots it fills here (in the order it sends them).
  std::vector<std::vector<std::uint32_t>> send_, recv_;
  // The per-step exchange's buffers, kept from step to step.
  std::vector<std::vector<std::byte>> out_, in_;
  double exchange_s_ = 0.0, wait_s_ = 0.0;
};

}  // namespace finepack::parallel
