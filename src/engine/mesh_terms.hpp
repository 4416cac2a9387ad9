// A sphere's terms with a mesh wall, for the stepping path and the
// reference alike: the mesh's contacts (boundary/triangle_mesh.hpp), each
// matched to the history slot of the contact it continues, then each
// through the one pair evaluator.
//
// A contact continues last step's whose normal is nearest its own (a
// sphere sliding over a flat mesh keeps its one contact and its history
// across the triangles' edges, and one turning over a convex edge keeps
// it as its normal turns); a contact that continues none takes a free
// slot; a slot no contact continues has ended.
#pragma once

#include <cstddef>
#include <cstdint>

#include "boundary/wall.hpp"
#include "model/pair_evaluator.hpp"

namespace finepack {

// The history slots of a mesh wall w's contact k within a sphere's row
// of wall slots (boundary/wall.hpp): its shear and contact flag, and its
// last normal (kept in a shear slot whose flag stays 0).
inline std::size_t mesh_contact_slot(const PlacedWall& wall, std::size_t w, std::size_t k) {
  return k == 0 ? w : wall.extra_slot + (k - 1);
}
inline std::size_t mesh_normal_slot(const PlacedWall& wall, std::size_t k) {
  return wall.extra_slot + (kMeshContacts - 1) + k;
}

// Whether the sphere whose row of wall flags is `contact` touched mesh
// wall w last step.
inline bool mesh_held(const PlacedWall& wall, std::size_t w, const std::uint8_t* contact) {
  bool held = false;
  for (std::size_t k = 0; k < kMeshContacts; ++k)
    held |= contact[mesh_contact_slot(wall, w, k)] != 0;
  return held;
}

// A mesh's contacts with a sphere of radius r are looked for within r +
// reach, reach how far past touching the wall acts (its attraction's
// cut-off, or the normal law's hold past touching: JKR's); farther, a
// contact has ended (the evaluator would end it).
inline std::size_t mesh_contacts_of(const PlacedWall& wall, const Vec3& x, double r, double reach,
                                    WallPoint* at) {
  return mesh_points(wall, x, r + reach, at);
}

// The sphere (velocity v, spin omega, radius r) with mesh wall w of
// constants c, whose contacts with it (mesh_contacts_of) are at[0 ..
// count): `shear`, `contact` its row of wall slots, advanced. add(terms,
// normal) per contact, nearest first. Returns whether any.
template <class Model, class Add>
bool mesh_terms(const PlacedWall& wall, std::size_t w, const typename Model::Constants& c,
                const WallPoint* at, std::size_t count, const Vec3& v, const Vec3& omega, double r,
                double inertia, double dt, bool attract, Vec3* shear, std::uint8_t* contact,
                Add&& add) {
  const bool held = mesh_held(wall, w, contact);
  if (count == 0 && !held) return false;
  int slot_of[kMeshContacts];
  bool taken[kMeshContacts] = {};
  for (std::size_t i = 0; i < count; ++i) {
    slot_of[i] = -1;
    double best = 0.0;  // the same side at least
    for (std::size_t k = 0; k < kMeshContacts; ++k) {
      if (taken[k] || contact[mesh_contact_slot(wall, w, k)] == 0) continue;
      const double d = dot(at[i].normal, shear[mesh_normal_slot(wall, k)]);
      if (d > best) best = d, slot_of[i] = static_cast<int>(k);
    }
    if (slot_of[i] >= 0) taken[slot_of[i]] = true;
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (slot_of[i] >= 0) continue;
    // A free slot, else (every slot held by a contact none continues) the
    // first untaken one.
    int free = -1, untaken = -1;
    for (std::size_t k = 0; k < kMeshContacts; ++k) {
      if (taken[k]) continue;
      if (untaken < 0) untaken = static_cast<int>(k);
      if (free < 0 && contact[mesh_contact_slot(wall, w, k)] == 0) free = static_cast<int>(k);
    }
    slot_of[i] = free >= 0 ? free : untaken;
    taken[slot_of[i]] = true;
    const std::size_t s = mesh_contact_slot(wall, w, static_cast<std::size_t>(slot_of[i]));
    contact[s] = 0;
    shear[s] = Vec3{};
  }
  for (std::size_t k = 0; k < kMeshContacts; ++k) {
    if (taken[k]) continue;
    const std::size_t s = mesh_contact_slot(wall, w, k);
    contact[s] = 0;  // ended
    shear[s] = Vec3{};
  }
  using Eval = model::PairEvaluator<Model>;
  for (std::size_t i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(slot_of[i]);
    const std::size_t s = mesh_contact_slot(wall, w, k);
    const model::WallTerms fl = Eval::wall(c, at[i].normal, at[i].distance - r, v, at[i].velocity,
                                           omega, r, inertia, dt, shear[s], contact[s], attract);
    shear[mesh_normal_slot(wall, k)] = at[i].normal;
    add(fl, at[i].normal);
  }
  return count > 0;
}

}  // namespace finepack
