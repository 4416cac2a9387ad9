// A contact model: one part of each kind (model/parts.hpp), composed at
// compile time (as MercuryDPM's Species<Normal, Friction, Adhesive>), and
// chosen once per evaluation from the run's switches (with_model), never
// per contact. The pair evaluator (pair_evaluator.hpp) runs its parts'
// stages; every path that evaluates a pair or a wall contact goes through
// it.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "laws/material.hpp"
#include "laws/switches.hpp"
#include "model/parts.hpp"

namespace finepack::model {

// The run's resolved distances beyond touching (m). A part's reach is how
// far beyond touching it acts; the run's reach is the largest.
struct Reaches {
  double cutoff = 0.0;  // Hamaker's h_cut, the cohesion part's reach (0 without it)
  double normal = 0.0;  // the normal part's for the largest pair (JKR's -delta_b; 0 for Hertz, DMT)
  [[nodiscard]] double reach() const { return cutoff > normal ? cutoff : normal; }
};

template <class N, class C, class R>
struct ContactModel {
  using Normal = N;
  using Cohesion = C;
  using Rolling = R;
  using Tangential = TangentialPart;
  // An adhesive normal law already holds the spheres' adhesion: a cohesion
  // part at a distance beside it would count it twice.
  static constexpr bool kValid = !(N::kAdhesive && C::kActsAtDistance);

  // The constants of one pair of materials (a sphere pair, or a sphere and
  // a wall), as each part reads them.
  struct Constants {
    typename N::Constants normal;
    typename TangentialPart::Constants tangential;
    typename C::Constants cohesion;
    typename R::Constants rolling;
  };
  // history_dt: the time over which the shear advances (0: evaluate only).
  static Constants constants(const laws::MaterialPair& m, const laws::LawSwitches& on,
                             const Reaches& reaches, double history_dt) {
    return {N::constants(m, on), TangentialPart::constants(m, on, history_dt),
            C::constants(m, reaches.cutoff), R::constants(m)};
  }
};

// The name of each kind's part that the switches choose.
struct PartNames {
  std::string_view normal, cohesion, rolling;
};
inline PartNames chosen_parts(const laws::LawSwitches& on) {
  return {on.normal_law, on.vdw ? laws::Hamaker::kName : laws::NoCohesion::kName,
          on.rolling && on.rolling_mode == laws::RelativeRolling::kName
              ? laws::RelativeRolling::kName
              : laws::AbsoluteRolling::kName};
}

// Calls f.template operator()<Model>() for the model the switches choose.
// A combination that is not valid (ContactModel::kValid) is refused where
// the case is read; here it throws std::logic_error.
template <class F>
decltype(auto) with_model(const laws::LawSwitches& on, F&& f) {
  const PartNames names = chosen_parts(on);
  return NormalParts::visit(names.normal, [&]<class N>() -> decltype(auto) {
    return CohesionParts::visit(names.cohesion, [&]<class C>() -> decltype(auto) {
      return RollingParts::visit(names.rolling, [&]<class R>() -> decltype(auto) {
        using M = ContactModel<N, C, R>;
        if constexpr (M::kValid) {
          return f.template operator()<M>();
        } else {
          throw std::logic_error("the normal law " + std::string(N::kName) +
                                 " holds its own adhesion: no cohesion part beside it");
          return f.template operator()<ContactModel<N, laws::NoCohesion, R>>();
        }
      });
    });
  });
}

// The material constants the chosen parts read, each once: a material of
// the run must give these (laws::kMaterialKeys, every material's, first).
inline std::vector<laws::MaterialKey> material_keys_read(const laws::LawSwitches& on) {
  std::vector<laws::MaterialKey> keys(laws::kMaterialKeys.begin(), laws::kMaterialKeys.end());
  const auto add = [&](const auto& part_keys) {
    for (const laws::MaterialKey& k : part_keys) {
      if (k.field == &laws::Material::damping && !on.damping) continue;
      bool known = false;
      for (const laws::MaterialKey& have : keys) known = known || have.key == k.key;
      if (!known) keys.push_back(k);
    }
  };
  const PartNames names = chosen_parts(on);
  NormalParts::visit(names.normal, [&]<class P>() { add(P::kKeys); });
  if (on.tangential) add(TangentialPart::kKeys);
  CohesionParts::visit(names.cohesion, [&]<class P>() { add(P::kKeys); });
  if (on.rolling) RollingParts::visit(names.rolling, [&]<class P>() { add(P::kKeys); });
  return keys;
}

}  // namespace finepack::model
