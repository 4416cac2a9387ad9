// The parts a contact model is composed of, one list per kind. Adding a
// part is its file under src/laws and one line here: the parameter table,
// the case file's choices, the dispatch of the stepping path and of the
// reference, the time step and `finepack info` all read these lists
// (docs/ARCHITECTURE.md, "To add a law").
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "laws/dmt.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"
#include "laws/jkr.hpp"
#include "laws/mindlin.hpp"
#include "laws/rolling.hpp"

namespace finepack::model {

template <class... Parts>
struct PartList {
  static constexpr std::size_t kSize = sizeof...(Parts);
  static constexpr std::string_view kNames[] = {Parts::kName...};

  // Calls f.template operator()<P>() for the part named `name`; throws
  // std::invalid_argument for a name not in the list.
  template <class F>
  static decltype(auto) visit(std::string_view name, F&& f) {
    return visit_from<0, Parts...>(name, f);
  }
  // Calls f.template operator()<P>() for every part, in order.
  template <class F>
  static void for_each(F&& f) {
    (f.template operator()<Parts>(), ...);
  }
  [[nodiscard]] static bool has(std::string_view name) {
    for (const std::string_view n : kNames)
      if (n == name) return true;
    return false;
  }

 private:
  template <std::size_t K, class P, class... Rest, class F>
  static decltype(auto) visit_from(std::string_view name, F& f) {
    if (name == P::kName) return f.template operator()<P>();
    if constexpr (sizeof...(Rest) > 0) {
      return visit_from<K + 1, Rest...>(name, f);
    } else {
      throw std::invalid_argument("no contact model part named \"" + std::string(name) + "\"");
    }
  }
};

// forces.normal_law
using NormalParts = PartList<laws::Hertz, laws::Jkr, laws::Dmt>;
// forces.vdw: true is Hamaker's, false none
using CohesionParts = PartList<laws::NoCohesion, laws::Hamaker>;
// forces.rolling_mode
using RollingParts = PartList<laws::AbsoluteRolling, laws::RelativeRolling>;
// The tangential part has one choice, switched off as a zero factor.
using TangentialPart = laws::Mindlin;

}  // namespace finepack::model
