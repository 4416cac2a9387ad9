// DMT adhesion (Derjaguin, Muller & Toporov 1975), docs/PHYSICS.md section 2:
// for stiff, small spheres, whose adhesion acts around the contact without
// changing its shape (Tabor's parameter well below 1, where JKR's
// description is for soft, large ones): Hertz's viscoelastic force, clamped
// as Hertz's, less a constant pull of 2 pi w R* while the surfaces touch,
//   Fn = max(0, E sqrt(R* xi) ((2/3) xi - gamma v_n)) - 2 pi w R*.
// The pull-off force is the pull itself, 2 pi w R* (4/3 of JKR's); a contact
// forms and ends at touching (no hysteresis, no reach). The load that
// friction and rolling resistance scale with is the Hertz force plus the
// pull (|F_elastic + 2 F_pull-off|, as LAMMPS' granular dmt), so that w = 0
// gives back Hertz exactly.
#pragma once

#include <numbers>

#include "core/lanes.hpp"
#include "laws/hertz.hpp"
#include "laws/jkr.hpp"
#include "laws/part.hpp"

namespace finepack::laws {

// The pull while in contact, and the pull-off force: 2 pi w R* (N).
template <class L>
inline L dmt_pull(L r_eff, double w) {
  return 2.0 * std::numbers::pi * w * r_eff;
}

// The normal force at overlap xi >= 0 without damping (N): the closed form
// the checks compare with.
inline double dmt_force(double modulus, double r_eff, double w, double overlap) {
  return hertz_force(modulus, r_eff, overlap, 0.0, 0.0) - dmt_pull(r_eff, w);
}

// The part.
struct Dmt {
  static constexpr std::string_view kName = "dmt";
  static constexpr std::string_view kSummary = "DMT adhesion: Hertz less 2 pi w R*";
  static constexpr bool kAdhesive = true;
  static constexpr bool kHoldsPastTouching = false;
  static constexpr std::array kKeys{kDampingKey, kWorkOfAdhesionKey};

  struct Constants {
    double modulus;  // E of the pair, Pa
    double gamma;    // damping time, s (0: forces.damping off)
    double w;        // work of adhesion, J/m^2
  };
  static Constants constants(const MaterialPair& m, const LawSwitches& on) {
    return {on.normal ? m.modulus : 0.0, on.damping ? m.damping : 0.0, m.work_of_adhesion};
  }
  static double reach(const Constants& /*c*/, double /*r_eff*/) { return 0.0; }
  static double pull_off(const Constants& c, double r_eff) { return dmt_pull(r_eff, c.w); }
  // The pull is a constant force, no stiffness: Hertz's collision time.
  static void time_scales(const Constants& c, const PairScale& p, TimeScales& out) {
    Hertz::time_scales({c.modulus, c.gamma}, p, out);
  }

  // In contact where Hertz is, with Hertz's terms less the pull.
  template <class L, class M>
  static M in_contact(const Constants& c, L overlap, L r_eff, M was_contact) {
    return Hertz::in_contact(Hertz::Constants{c.modulus, c.gamma}, overlap, r_eff, was_contact);
  }
  template <class L, class M>
  static NormalTerms<L, M> terms(const Constants& c, M contact, L overlap, L r_eff, L vn) {
    const NormalTerms<L, M> hertz =
        Hertz::terms(Hertz::Constants{c.modulus, c.gamma}, contact, overlap, r_eff, vn);
    const L pull = lanes::select(contact, dmt_pull(r_eff, c.w), L{});
    return {hertz.force - pull, hertz.force + pull, hertz.slip_overlap, hertz.clamped, pull};
  }
};

}  // namespace finepack::laws
