// DMT adhesion (docs/PHYSICS.md section 2): the law against its closed
// forms (the pull-off force, the force-overlap curve, Hertz at w = 0), a
// sphere resting on the floor against the overlap its weight and the pull
// give, and a head-on collision against LAMMPS' granular dmt and the
// energy balance.
#include "laws/dmt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laws/hertz.hpp"
#include "verify/adhesive_cases.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/list_case.hpp"
#include "verify/measure.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;  // m
constexpr double kW = 0.06;        // J/m^2, twice LAMMPS' surface energy 0.03

double modulus() { return paper_material().contact_modulus(); }
double e_star() { return 0.5 * modulus(); }
double sphere_mass() {
  return 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * paper_material().density;
}
// The part's normal force at overlap delta > 0 without damping.
double law_force(double r_eff, double delta, double w = kW) {
  const laws::Dmt::Constants c{modulus(), 0.0, w};
  return laws::Dmt::terms(c, true, delta, r_eff, 0.0).force;
}
// DMT's closed form, in its own words: (4/3) E* sqrt(R*) delta^{3/2} - 2 pi w R*.
double closed_form(double r_eff, double delta) {
  return 4.0 / 3.0 * e_star() * std::sqrt(r_eff) * std::pow(delta, 1.5) -
         2.0 * std::numbers::pi * kW * r_eff;
}
// The overlap where Hertz's elastic force, (4/3) E* sqrt(R*) delta^{3/2},
// equals `load` (N).
double hertz_overlap(double r_eff, double load) {
  return std::pow(load / (4.0 / 3.0 * e_star() * std::sqrt(r_eff)), 2.0 / 3.0);
}

void law_checks(CheckTable& table) {
  const double r_eff = 0.5 * kRadius;
  double least = 0.0;
  for (int k = 0; k <= 20000; ++k)
    least = std::min(least, law_force(r_eff, 1e-15 + 3e-7 * k / 20000.0));
  table.relative("largest pull over the contact = pull-off force 2 pi w R*", -least,
                 2.0 * std::numbers::pi * kW * r_eff, 1e-9, "N");
  // Rounding of the two forms (a few ulp of the largest term) and the
  // cancellation near the force's zero, which the samples avoid.
  for (double delta : {1e-9, 3e-8, 3e-7, 1e-6}) {
    table.relative(fmt::format("force at an overlap of {:g} m against the closed form", delta),
                   law_force(r_eff, delta), closed_form(r_eff, delta), 1e-12, "N");
  }
  // Without adhesion the part is Hertz's, bit for bit (damping on).
  const laws::Dmt::Constants dmt{modulus(), 1e-6, 0.0};
  const laws::NormalTerms<double> with_w0 = laws::Dmt::terms(dmt, true, 2e-7, r_eff, -0.05);
  const laws::NormalTerms<double> hertz =
      laws::Hertz::terms(laws::Hertz::Constants{modulus(), 1e-6}, true, 2e-7, r_eff, -0.05);
  table.relative("w = 0: Hertz's force", with_w0.force, hertz.force, 0.0, "N");
  table.relative("w = 0: Hertz's load", with_w0.load, hertz.load, 0.0, "N");
}

// A sphere set on the floor comes to rest (damping on) where Hertz's
// elastic force balances its weight and the pull (R* = R on the floor).
void resting_sphere(const Context& ctx, CheckTable& table) {
  const double overlap = resting_overlap(ctx, "dmt", kW, kRadius);
  const double load = sphere_mass() * 9.81 + 2.0 * std::numbers::pi * kW * kRadius;
  table.relative("sphere at rest on the floor: overlap under its weight and the pull", overlap,
                 hertz_overlap(kRadius, load), 1e-6, "m");
}

// LAMMPS (29 Sep 2021 update 2, Debian 12) on the same collision,
// docs/verification/lammps_dmt/README.md.
constexpr double kLammpsRestitution = 0.9998756;
constexpr double kLammpsMaxOverlap = 7.600575e-7;  // m
constexpr double kLammpsDuration = 8.195e-6;       // s
// The pull switches on and off inside a step: where it does moves the
// rebound speed by about 1e-4 and the contact's ends by a step (1e-9 s,
// 1.2e-4 of the duration); the trace's samples, 1e-8 s apart, place the
// ends to 1e-9 s by interpolation.
constexpr double kCollisionTol = 1e-3;

void collisions(const Context& ctx, CheckTable& table) {
  const double m_eff = 0.5 * sphere_mass(), r_eff = 0.5 * kRadius, v = 0.2;
  const ImpactResult hit = adhesive_head_on(ctx, "dmt", kW, v);
  table.relative("head-on at 0.2 m/s: restitution against LAMMPS' granular dmt",
                 hit.rebound / hit.approach, kLammpsRestitution, kCollisionTol, "-");
  table.relative("head-on at 0.2 m/s: restitution against energy conservation (no hysteresis)",
                 hit.rebound / hit.approach, 1.0, kCollisionTol, "-");
  table.relative("head-on at 0.2 m/s: largest overlap against LAMMPS' granular dmt",
                 hit.contact.max_overlap, kLammpsMaxOverlap, kCollisionTol, "m");
  table.relative("head-on at 0.2 m/s: contact duration against LAMMPS' granular dmt",
                 hit.contact.duration(), kLammpsDuration, kCollisionTol, "s");
  // The energy balance: (1/2) m* v^2 + 2 pi w R* delta = (8/15) E* sqrt(R*) delta^{5/2}.
  const double pull = 2.0 * std::numbers::pi * kW * r_eff;
  double lo = 0.0, hi = 1e-5;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double stored =
        8.0 / 15.0 * e_star() * std::sqrt(r_eff) * std::pow(mid, 2.5) - pull * mid;
    (stored < 0.5 * m_eff * v * v ? lo : hi) = mid;
  }
  table.relative("head-on at 0.2 m/s: largest overlap against the energy balance",
                 hit.contact.max_overlap, lo, kCollisionTol, "m");
}

void run(const Context& ctx, CheckTable& table) {
  law_checks(table);
  resting_sphere(ctx, table);
  collisions(ctx, table);
}

constexpr const char* kDoc = R"(DMT adhesion (`forces.normal_law = "dmt"`, work of
adhesion `material.work_of_adhesion` = 0.06 J/m^2 here) for the paper's 50 um
spheres: Hertz's force less a constant pull of 2 pi w R* while the surfaces
touch. The law against Derjaguin, Muller & Toporov's closed forms: its largest
pull over the contact is the pull-off force 2 pi w R* (tolerance 1e-9: a scan
on the law), its force at overlaps from 1 nm to 1 um is
(4/3) E* sqrt(R*) delta^{3/2} - 2 pi w R* (1e-12: two spellings of one
formula), and with w = 0 it is Hertz's part, bit for bit. A sphere set on the
floor comes to rest where Hertz's force balances its weight and the pull
(1e-6: the residual motion after 2 ms of damping). Two spheres head-on at
0.2 m/s with no damping: the pull acts the same way in and out, so they
rebound at their speed, and reach the overlap the energy balance gives; both
against LAMMPS' `pair_style granular` with `dmt` on the same collision (input
and results in docs/verification/lammps_dmt), with the contact's duration
(1e-3: where the pull switches on and off inside a step of 1e-9 s).)";

}  // namespace

Family dmt_family() { return {"dmt", "DMT adhesion", run, kDoc, {}}; }

}  // namespace finepack::verify
