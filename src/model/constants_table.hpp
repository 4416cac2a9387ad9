// The constants of a contact model for every pair of the run's materials
// and for each with each wall (the floor first), made once per force evaluation from the
// materials' mixed pairs (model/materials.hpp): a few values per pair of
// materials, never per contact.
#pragma once

#include <cstddef>
#include <vector>

#include "laws/switches.hpp"
#include "model/contact_model.hpp"
#include "model/materials.hpp"

namespace finepack::model {

template <class Model>
struct ConstantsTable {
  using Constants = typename Model::Constants;
  std::vector<Constants> pairs;  // materials a, b: pairs[a * materials + b]
  // Material a with wall w (0: the floor): walls[w * materials + a].
  std::vector<Constants> walls;
  std::size_t materials = 0;
  std::size_t first = 0;  // the first sphere material's pair with itself

  ConstantsTable() = default;
  ConstantsTable(const MaterialSet& set, const laws::LawSwitches& on, const Reaches& reaches,
                 double history_dt) {
    fill(set, on, reaches, history_dt);
  }
  // Made anew in the storage it has (the stepping path's, every step,
  // allocates nothing after the first).
  void fill(const MaterialSet& set, const laws::LawSwitches& on, const Reaches& reaches,
            double history_dt) {
    materials = set.size();
    pairs.clear();
    walls.clear();
    for (std::size_t a = 0; a < materials; ++a) {
      for (std::size_t b = 0; b < materials; ++b)
        pairs.push_back(Model::constants(set.pair(a, b), on, reaches, history_dt));
    }
    for (std::size_t w = 0; w < set.wall_count(); ++w) {
      for (std::size_t a = 0; a < materials; ++a)
        walls.push_back(Model::constants(set.pair(a, set.wall(w)), on, reaches, history_dt));
    }
    first = set.sphere_materials[0] * (materials + 1);
  }
  [[nodiscard]] const Constants& pair(std::size_t a, std::size_t b) const {
    return pairs[a * materials + b];
  }
  [[nodiscard]] const Constants& wall(std::size_t w, std::size_t a) const {
    return walls[w * materials + a];
  }
};

// Whether the pairs of the spheres' materials differ in their constants
// (or, with absolute rolling friction, a wall's mu_r from theirs): each
// pair then reads its own, and the sums weight each load by its mu_r.
inline bool several_constants(const MaterialSet& set, const laws::LawSwitches& on) {
  if (set.size() == 1) return false;
  if (!set.uniform_pairs()) return true;
  if (!on.rolling || chosen_parts(on).rolling != laws::AbsoluteRolling::kName) return false;
  const double mu_r = set.pair(set.sphere_materials[0], set.sphere_materials[0]).rolling_friction;
  for (std::size_t w = 0; w < set.wall_count(); ++w) {
    for (const std::uint16_t a : set.sphere_materials)
      if (set.pair(a, set.wall(w)).rolling_friction != mu_r) return true;
  }
  return false;
}

}  // namespace finepack::model
