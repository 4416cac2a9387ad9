// The run's materials: each sphere's (Particles::material indexes them),
// the walls' (the floor's), and the pair table that overrides the mixing
// rules for named pairs (docs/PHYSICS.md section 6). A pair's constants are
// mixed once per pair of materials (laws::mix_materials), never per contact.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "laws/material.hpp"

namespace finepack::model {

struct PairTableEntry {
  std::uint16_t a = 0, b = 0;  // material indices, either order
  laws::PairOverrides values;
};

struct MaterialSet {
  std::vector<std::string> names{"default"};
  std::vector<laws::Material> materials{laws::Material{}};
  std::vector<PairTableEntry> pair_table;
  std::uint16_t floor = 0;  // the floor's material
  // The materials of the walls after the floor ([[walls]], in order).
  std::vector<std::uint16_t> walls;
  // The materials the spheres are made of (set when the case is prepared).
  std::vector<std::uint16_t> sphere_materials{0};

  [[nodiscard]] std::size_t size() const { return materials.size(); }

  // The constants of materials a and b together.
  [[nodiscard]] laws::MaterialPair pair(std::size_t a, std::size_t b) const {
    laws::PairOverrides o;
    for (const PairTableEntry& e : pair_table) {
      if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) o = e.values;
    }
    return laws::mix_materials(materials[a], materials[b], o);
  }

  // Whether every pair of the spheres' materials has the same constants
  // (several materials that differ only in density, or one): the stepping
  // path then reads one set for every pair.
  [[nodiscard]] bool uniform_pairs() const {
    const laws::MaterialPair first = pair(sphere_materials[0], sphere_materials[0]);
    for (const std::uint16_t a : sphere_materials)
      for (const std::uint16_t b : sphere_materials)
        if (!(pair(a, b) == first)) return false;
    return true;
  }
  // The material of wall w (0: the floor; then the [[walls]]).
  [[nodiscard]] std::uint16_t wall(std::size_t w) const { return w == 0 ? floor : walls[w - 1]; }
  // The number of walls, the floor included.
  [[nodiscard]] std::size_t wall_count() const { return 1 + walls.size(); }

  // The index of the material named `name`, or size() for none.
  [[nodiscard]] std::size_t find(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return k;
    return names.size();
  }
};

}  // namespace finepack::model
