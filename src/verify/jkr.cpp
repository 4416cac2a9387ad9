// JKR adhesion (docs/PHYSICS.md section 2): the law against JKR's closed
// forms (the pull-off force, the contact radius under load), a sphere
// resting on the floor against the contact radius its weight gives, and a
// head-on collision against LAMMPS' granular jkr and the energy balance.
#include "laws/jkr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "verify/adhesive_cases.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/list_case.hpp"
#include "verify/measure.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;  // m
constexpr double kW = 0.06;        // J/m^2, twice LAMMPS' surface energy 0.03
constexpr double kLawTol = 1e-9;

double e_star() { return laws::jkr_modulus(paper_material().contact_modulus()); }
double sphere_mass() {
  return 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * paper_material().density;
}
double law_force(double r_eff, double overlap) {
  return laws::jkr_elastic_force(e_star(), r_eff, kW,
                                 laws::jkr_contact_radius(e_star(), r_eff, kW, overlap));
}

// The law alone: its largest pull over the contact's range (a scan) and its
// contact radius where its force equals a load (bisection), against JKR.
void law_checks(CheckTable& table) {
  const double r_eff = 0.5 * kRadius;
  const double d_break = laws::jkr_break_overlap(e_star(), r_eff, kW);
  double least = 0.0;
  for (int k = 0; k <= 20000; ++k)
    least = std::min(least, law_force(r_eff, d_break + (3e-7 - d_break) * k / 20000.0));
  table.relative("largest pull over the contact = pull-off force 3/2 pi w R*", -least,
                 laws::jkr_pull_off_force(r_eff, kW), kLawTol, "N");
  const double pull_off = laws::jkr_pull_off_force(r_eff, kW);
  for (double load : {-0.5 * pull_off, 0.0, 10.0 * pull_off}) {
    double lo = d_break, hi = 1e-4;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (law_force(r_eff, mid) < load ? lo : hi) = mid;
    }
    table.relative(
        fmt::format("contact radius under a load of {:g} pull-off forces", load / pull_off),
        laws::jkr_contact_radius(e_star(), r_eff, kW, lo),
        laws::jkr_radius_under_load(e_star(), r_eff, kW, load), kLawTol, "m");
  }
}

// A sphere set on the floor comes to rest (damping on) at the overlap where
// the law's force balances its weight: the contact radius there against
// JKR's radius under that load (R* = R on the floor).
void resting_sphere(const Context& ctx, CheckTable& table) {
  const double overlap = resting_overlap(ctx, "jkr", kW, kRadius);
  const double weight = sphere_mass() * 9.81;
  table.relative("sphere at rest on the floor: contact radius under its weight",
                 laws::jkr_contact_radius(e_star(), kRadius, kW, overlap),
                 laws::jkr_radius_under_load(e_star(), kRadius, kW, weight), 1e-6, "m");
}

// Two spheres head-on at relative speed v, no damping, no friction, dt =
// 1e-9 s as in the LAMMPS run: the relative speed after the collision.
ImpactResult head_on(const Context& ctx, double v) { return adhesive_head_on(ctx, "jkr", kW, v); }

// Energy lost in a collision without damping: the work of the contact's
// force from touching to its break, -int_{delta_b}^{0} F d delta (the
// approach gains nothing before touching, the separation gives it back
// only down to delta_b), by the trapezoid rule on the law.
double hysteresis_loss(double r_eff) {
  const double d_break = laws::jkr_break_overlap(e_star(), r_eff, kW);
  constexpr int kSteps = 200000;
  double work = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const double a = d_break * (1.0 - static_cast<double>(k) / kSteps);
    const double b = d_break * (1.0 - static_cast<double>(k + 1) / kSteps);
    work += 0.5 * (law_force(r_eff, a) + law_force(r_eff, b)) * (b - a);
  }
  return -work;
}

// LAMMPS (29 Sep 2021 update 2, Debian 12) on the same collision,
// docs/verification/lammps_jkr/README.md: e = 0.90358 at 0.2 m/s, capture
// between 0.085 and 0.086 m/s.
constexpr double kLammpsRestitution = 0.90358;
constexpr double kLammpsMaxOverlap = 6.376252e-7;  // m
// Where the touch and the break fall inside a step moves e by about 2e-4
// at dt = 1e-9 s (LAMMPS' own runs at 1e-9 and 1e-10 s differ by 1e-4).
constexpr double kCollisionTol = 1e-3;

void collisions(const Context& ctx, CheckTable& table) {
  const double m_eff = 0.5 * sphere_mass();
  const double loss = hysteresis_loss(0.5 * kRadius);
  const double v = 0.2;
  const ImpactResult fast = head_on(ctx, v);
  const double e = fast.rebound / fast.approach;
  table.relative("head-on at 0.2 m/s: restitution against LAMMPS' granular jkr", e,
                 kLammpsRestitution, kCollisionTol, "-");
  table.relative("head-on at 0.2 m/s: largest overlap against LAMMPS' granular jkr",
                 fast.contact.max_overlap, kLammpsMaxOverlap, kCollisionTol, "m");
  table.relative("head-on at 0.2 m/s: restitution against the energy balance", e,
                 std::sqrt(1.0 - 2.0 * loss / (m_eff * v * v)), kCollisionTol, "-");
  const double capture = std::sqrt(2.0 * loss / m_eff);
  if (ctx.quick) return;
  // Just below and above the capture speed the energy balance gives
  // (0.0856 m/s; LAMMPS: between 0.085 and 0.086 m/s).
  const ImpactResult slow = head_on(ctx, 0.97 * capture);
  const ImpactResult brisk = head_on(ctx, 1.03 * capture);
  const double d_break = laws::jkr_break_overlap(e_star(), 0.5 * kRadius, kW);
  table.at_least("head-on 3% below the capture speed: still in contact (overlap at the end)",
                 -slow.separation, d_break, "m");
  table.at_least("head-on 3% above the capture speed: apart (gap at the end)", brisk.separation,
                 -2.0 * d_break, "m");
}

void run(const Context& ctx, CheckTable& table) {
  law_checks(table);
  resting_sphere(ctx, table);
  collisions(ctx, table);
}

constexpr const char* kDoc = R"(JKR adhesion (`forces.normal_law = "jkr"`, work of
adhesion `material.work_of_adhesion` = 0.06 J/m^2 here) for the paper's 50 um
spheres. The law against Johnson, Kendall & Roberts' closed forms: the largest
pull over the contact's range is the pull-off force 3/2 pi w R*, and where its
force equals a load P the contact radius is JKR's
a^3 = (3R*/(4E*)) (P + 3 pi w R* + sqrt(6 pi w R* P + (3 pi w R*)^2)) (tolerance
1e-9: a scan and a bisection on the law, to rounding). A sphere set on the
floor comes to rest where that radius holds for its weight (1e-6: the
residual motion after 2 ms of damping). Two spheres head-on at 0.2 m/s with
no damping lose the energy of the contact's hysteresis (the contact forms at
touching and breaks at delta_b, where the pull reaches the pull-off force):
their restitution against LAMMPS' `pair_style granular` with `jkr` on the same
collision (input and results in docs/verification/lammps_jkr) and against
the energy balance, the law's work integrated from delta_b to 0 (1e-3: where
the touch and the break fall inside a step of 1e-9 s). Just below the
capture speed that balance gives they stick, just above they separate.)";

}  // namespace

Family jkr_family() { return {"jkr", "JKR adhesion", run, kDoc, {}}; }

}  // namespace finepack::verify
