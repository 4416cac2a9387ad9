// What every part of a contact model declares beside its law
// (docs/ARCHITECTURE.md, "Contact models from parts"): the material
// constants it reads (its rows of the parameter table), the time scales it
// sets for the safe step, and for the normal parts the terms they give a
// contact. A part is a type with these as static members; model/parts.hpp
// lists them and model/contact_model.hpp composes one of each kind.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "core/lanes.hpp"
#include "laws/material.hpp"

namespace finepack::laws {

// The bound a material constant must keep (checked where a case is read).
enum class Bound { kAny, kPositive, kNonNegative, kPoisson };

// A material constant a part reads: its key (in [material] and in each
// [[materials]] entry), unit, meaning, its place in Material, its bound.
struct MaterialKey {
  std::string_view key;
  std::string_view unit;
  std::string_view help;
  double Material::*field;
  Bound bound;
};

// The constants every material has, whatever the parts: its density and
// its elastic constants.
inline constexpr std::array<MaterialKey, 3> kMaterialKeys{
    {{"density", "kg/m^3", "particle density rho", &Material::density, Bound::kPositive},
     {"youngs_modulus", "Pa", "Young's modulus Y", &Material::youngs_modulus, Bound::kPositive},
     {"poisson_ratio", "-", "Poisson's ratio sigma, in (-1, 0.5)", &Material::poisson_ratio,
      Bound::kPoisson}}};

// What a part's time scales are evaluated for: the pair of the smallest
// sphere with itself, with the largest and with a wall (R*, m*), hit at the
// largest expected speed.
struct PairScale {
  double r_eff;         // m, R*
  double m_eff;         // kg, m*
  double impact_speed;  // m/s
};

// A time the safe step must resolve: the step is at most period / steps.
struct TimeScale {
  std::string_view what;  // "Hertz collision time", ...
  double period;          // s
  double steps;           // steps it needs
};
using TimeScales = std::vector<TimeScale>;

// The normal part's terms for one contact (all zero out of contact), in
// lanes L with masks M (core/lanes.hpp).
template <class L, class M = decltype(lanes::less(L{}, L{}))>
struct NormalTerms {
  L force;         // N, along n (positive pushes apart; an adhesive law's may pull)
  L load;          // N, >= 0: the normal load that friction and rolling resistance scale with
  L slip_overlap;  // m: Mindlin's shear_max is the slip ratio times this
  M clamped;       // damping would have made the contact's force attractive
  L adhesion;      // N, an adhesive law's pull inside `force` (0 for Hertz)
};

}  // namespace finepack::laws
