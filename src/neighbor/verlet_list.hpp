// Half Verlet list with per-contact history, docs/PHYSICS.md section 3.
//
// Row i (CSR) holds the partners j > i within R_i + R_j + reach + skin at the
// last build, sorted ascending. Beside each entry, column-wise, the contact
// history: the tangential displacement xi_t of i relative to j and whether
// the pair touched at the last step.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "boundary/domain.hpp"
#include "core/hot_array.hpp"
#include "core/vec3.hpp"
#include "state/particles.hpp"

namespace finepack {

class CellGrid;

// Everything the list holds, for checkpoints: restoring it gives a run that
// continues bit for bit.
struct VerletListState {
  HotArray<std::uint32_t> row_start, partner;
  HotArray<Vec3> built_at, shear, wall_shear;
  HotArray<std::uint8_t> contact, wall_contact;
  std::uint64_t builds = 0;
  double skin = 0.0;  // m, the skin of this list (it may change at each rebuild)
};

// The same, by reference to a live list, for writing a checkpoint without
// copying it.
struct VerletListView {
  const HotArray<std::uint32_t>& row_start;
  const HotArray<std::uint32_t>& partner;
  const HotArray<Vec3>& built_at;
  const HotArray<Vec3>& shear;
  const HotArray<Vec3>& wall_shear;
  const HotArray<std::uint8_t>& contact;
  const HotArray<std::uint8_t>& wall_contact;
  std::uint64_t builds;
  double skin;
};

struct RebuildStats {
  std::size_t pairs = 0;
  std::size_t history_kept = 0;  // contacts carried over
  std::size_t history_lost = 0;  // contacts with no entry in the new list (must stay 0)
};

// A contact's history by the tags of its two particles, i before j in
// storage order: xi_t is i's tangential displacement relative to j.
struct CarriedContact {
  std::uint32_t tag_i, tag_j;
  Vec3 shear;
};

// What a rebuild of one process's share of a decomposed run takes from the
// whole run (parallel/partition.hpp): the grid of all the particles, so
// that the share's particles fall in the cells and order they have in a
// one-process run, and the contact histories of the share's pairs.
struct ShareFrame {
  double max_radius = 0.0;        // m, of all the particles
  double z_lo = 0.0, z_hi = 0.0;  // m, the height all the positions span
  std::vector<CarriedContact> carried;
  // Per slot, whether this process owns the particle (the others are
  // copies of its neighbours'); re-ordered with the particles. Pairs of two
  // copies are not listed.
  std::vector<std::uint8_t>* owned = nullptr;
};

// The largest centre distance at which two spheres of radius max_radius
// interact, within a Verlet list of this skin: 2 R_max + reach + skin (m),
// reach the distance beyond touching within which pairs interact. The one
// formula of the range: for the list, the box's size check and the
// processes' columns.
inline double interaction_range(double max_radius, double reach, double skin) {
  return 2.0 * max_radius + reach + skin;
}

class VerletList {
 public:
  // reach: extra interaction range beyond touching (the vdW cut-off);
  // skin: the list's margin for motion between rebuilds.
  VerletList(double reach, double skin) : reach_(reach), skin_(skin) {}

  // Re-orders the particles by cell for locality (when `sort` is true),
  // rebuilds the list and carries every contact's history over by tag.
  // The positions must lie in the box in x and y (Domain::wrap), as the
  // engine keeps them: separations take the minimum image by one shift.
  // With `share`, the grid and the histories come from it instead (see
  // ShareFrame), and cell_of() gives each slot's cell.
  RebuildStats rebuild(Particles& particles, const Domain& domain, bool sort,
                       const ShareFrame* share = nullptr);
  // The touching pairs with their histories, by tag.
  [[nodiscard]] std::vector<CarriedContact> contacts(const Particles& particles) const;
  // Removes the particles whose `gone` is nonzero (slots), with their wall
  // histories; the other pairs' histories wait for the rebuild, which must
  // come next, before any force is evaluated.
  void drop(Particles& particles, const std::vector<std::uint8_t>& gone);
  // The largest radius of the run (m): a rebuild's range takes it even when
  // that sphere has left, so that the grid, and the order of the slots,
  // stays that of a decomposed run's (ShareFrame::max_radius).
  void set_largest_radius(double r) { largest_radius_ = r; }
  // Per slot, the number of its cell at the last rebuild with a ShareFrame
  // (the order of a one-process run's slots: cell, then tag).
  [[nodiscard]] const std::vector<std::uint32_t>& cell_of() const { return cell_of_; }

  // Positions at the last build and the squared displacement that calls for
  // a rebuild, (skin/2)^2: the stepping loop checks it in its drift pass
  // (kick_drift in src/integrate).
  [[nodiscard]] const HotArray<Vec3>& built_at() const { return built_at_; }
  [[nodiscard]] double move_limit2() const { return 0.25 * skin_ * skin_; }

  [[nodiscard]] std::size_t pair_count() const { return partner_.size(); }
  [[nodiscard]] std::uint32_t row_begin(std::size_t i) const { return row_start_[i]; }
  [[nodiscard]] std::uint32_t row_end(std::size_t i) const { return row_start_[i + 1]; }
  [[nodiscard]] std::uint32_t partner(std::size_t k) const { return partner_[k]; }
  // Partners and, per entry, the row (particle i) it belongs to, as arrays
  // for hot loops over entries (no row loop, pointers held in registers).
  [[nodiscard]] const std::uint32_t* partners() const { return partner_.data(); }
  [[nodiscard]] const std::uint32_t* rows() const { return row_of_.data(); }
  // Entry of the pair (i, j) with i < j, or -1.
  [[nodiscard]] std::int64_t find(std::uint32_t i, std::uint32_t j) const;

  // Contact history, one per entry.
  HotArray<Vec3> shear;
  HotArray<std::uint8_t> contact;
  // Sphere-wall history, wall_slots() per particle slot: slot i's with wall
  // w (0: the floor) at wall_slot(i, w), a mesh's further contacts after
  // the walls' (boundary/wall.hpp, kMaxWallSlots).
  HotArray<Vec3> wall_shear;
  HotArray<std::uint8_t> wall_contact;
  [[nodiscard]] std::size_t wall_slots() const { return slots_; }
  [[nodiscard]] std::size_t wall_slot(std::size_t i, std::size_t w) const { return i * slots_ + w; }
  // The history slots per particle (before the first rebuild or load).
  void set_wall_slots(std::size_t slots) { slots_ = slots; }

  [[nodiscard]] VerletListView view() const {
    return {row_start_, partner_,     built_at_, shear, wall_shear,
            contact,    wall_contact, builds_,   skin_};
  }
  void load(VerletListState state);

  [[nodiscard]] double skin() const { return skin_; }
  // The skin of the next rebuild (and of the list from then on).
  void set_skin(double skin) { skin_ = skin; }
  [[nodiscard]] double reach() const { return reach_; }
  // The reach of the next rebuild (a live edit's new cut-off), which must
  // come before the next evaluation.
  void set_reach(double reach) { reach_ = reach; }
  [[nodiscard]] std::size_t builds() const { return builds_; }

 private:
  // The rows from a grid of the particles' present positions, its cells
  // at least the interaction range and the skin wide.
  void build_rows(const Particles& particles, const Domain& domain, const CellGrid& grid,
                  const std::uint8_t* owned);
  void index_rows();

  double reach_;
  double skin_;
  std::size_t builds_ = 0;
  std::size_t slots_ = 1;
  HotArray<std::uint32_t> row_start_{0};
  HotArray<std::uint32_t> partner_;
  HotArray<std::uint32_t> row_of_;
  HotArray<Vec3> built_at_;
  std::vector<std::uint32_t> cell_of_;
  double largest_radius_ = 0.0;
  // After drop(): the histories the next rebuild carries over.
  std::optional<std::vector<CarriedContact>> pending_;
};

}  // namespace finepack
