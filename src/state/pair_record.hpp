// One interacting pair as seen at the end of a force evaluation, for output
// and analysis (contacts.csv, force distributions). Forces are those acting
// on particle i (slot) from particle j; j == wall(w) marks wall w (0: the
// floor, kFloor).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>

#include "core/vec3.hpp"

namespace finepack {

struct PairRecord {
  // The last ids are the walls': wall w is kFloor - w.
  static constexpr std::uint32_t kFloor = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t kWallIds = 256;
  static constexpr std::uint32_t wall(std::size_t w) {
    return kFloor - static_cast<std::uint32_t>(w);
  }

  std::uint32_t i = 0;    // slot of particle i
  std::uint32_t j = 0;    // slot of particle j, or wall(w)
  double overlap = 0.0;   // m, R_i + R_j - distance (negative: a gap)
  Vec3 normal_force;      // N, the normal part's (Hertz, JKR, DMT, with damping), on i
  Vec3 tangential_force;  // N, Mindlin-Deresiewicz, on i
  Vec3 vdw_force;         // N, Hamaker, on i
  bool contact = false;   // in contact: touching, or a JKR contact held in tension
  // N, on i: an adhesive normal law's pull (JKR's sqrt(8 pi w E* a^3), DMT's
  // 2 pi w R*) toward j (the floor: down), which normal_force includes;
  // zero for Hertz.
  Vec3 adhesion_force;
  Vec3 normal;  // unit, from j (a wall's surface) to i

  [[nodiscard]] bool with_wall() const { return j > kFloor - kWallIds; }
  // The wall of a record with_wall() (0: the floor).
  [[nodiscard]] std::size_t wall_index() const { return kFloor - j; }
};

// Receives the records of one force evaluation one at a time, so that the
// outputs never hold them all: at 2.4 records per sphere they would take
// 211 B per sphere, more than half the stepping state.
using PairVisitor = std::function<void(const PairRecord&)>;

}  // namespace finepack
