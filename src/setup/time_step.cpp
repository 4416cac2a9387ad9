#include "setup/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "laws/hamaker.hpp"
#include "laws/jkr.hpp"

namespace finepack {
namespace {

constexpr double kRayleighFraction = 0.2;
constexpr double kStepsPerCollision = 50.0;
// The vdW stiffness matters only while a gap closes through ~h_min, a transient:
// 20 steps per period keeps it accurate (Verlet is stable up to period / pi).
constexpr double kStepsPerVdwPeriod = 20.0;

double sphere_mass(double r, double density) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
}

}  // namespace

double hertz_collision_time(double modulus, double r_eff, double m_eff, double v) {
  const double e_star = 0.5 * modulus;
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

TimeStepReport safe_time_step(const MaterialParams& m, const LawSwitches& laws,
                              const TimeStepInputs& in) {
  TimeStepReport r;
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  r.rayleigh_time = std::numbers::pi * in.r_min * std::sqrt(m.density / shear_modulus) /
                    (0.1631 * m.poisson_ratio + 0.8766);

  // The vdW pull adds the speed gained falling from the cut-off to h_min.
  const double m_small = sphere_mass(in.r_min, m.density);
  const double m_large = sphere_mass(in.r_max, m.density);
  double capture_speed = 0.0;
  if (laws.vdw) {
    const double r_eff = in.floor ? in.r_min : 0.5 * in.r_min;
    const double m_eff = in.floor ? m_small : 0.5 * m_small;
    const double well = laws::hamaker_well_near_contact(m.hamaker, r_eff, m.min_separation);
    capture_speed = std::sqrt(2.0 * well / m_eff);
  }
  r.impact_speed = std::max(in.impact_speed + capture_speed, 1e-3);

  // Collisions that end soonest: the smallest sphere against itself, the
  // largest, and the floor (the stiffest partner).
  const double modulus = m.contact_modulus();
  double t = hertz_collision_time(modulus, 0.5 * in.r_min, 0.5 * m_small, r.impact_speed);
  const double rr = in.r_min * in.r_max / (in.r_min + in.r_max);
  const double mm = m_small * m_large / (m_small + m_large);
  t = std::min(t, hertz_collision_time(modulus, rr, mm, r.impact_speed));
  if (in.floor) t = std::min(t, hertz_collision_time(modulus, in.r_min, m_small, r.impact_speed));
  r.hertz_time = t;

  if (laws.vdw && m.hamaker > 0.0) {
    // Stiffness of the attraction at h_min, dF/dh ~ H R / (3 h^3), for the
    // smallest pair.
    const double r_eff = 0.5 * in.r_min;
    const double k = laws::hamaker_stiffness_near_contact(m.hamaker, r_eff, m.min_separation);
    r.vdw_period = 2.0 * std::numbers::pi * std::sqrt(0.5 * m_small / k);
  }

  if (laws.normal_law == NormalLaw::kJkr) {
    // The adhesive contact's stiffness at zero load for the smallest pair:
    // a settled or captured pair vibrates about it.
    const double k = laws::jkr_stiffness_at_zero_load(laws::jkr_modulus(modulus), 0.5 * in.r_min,
                                                      m.work_of_adhesion);
    r.jkr_period = 2.0 * std::numbers::pi * std::sqrt(0.5 * m_small / k);
  }

  const double by_rayleigh = kRayleighFraction * r.rayleigh_time;
  const double by_hertz = r.hertz_time / kStepsPerCollision;
  const double by_vdw = r.vdw_period > 0.0 ? r.vdw_period / kStepsPerVdwPeriod : INFINITY;
  const double by_jkr = r.jkr_period > 0.0 ? r.jkr_period / kStepsPerCollision : INFINITY;
  r.safe_dt = std::min({by_rayleigh, by_hertz, by_vdw, by_jkr});
  r.limited_by = r.safe_dt == by_hertz      ? "Hertz collision time"
                 : r.safe_dt == by_rayleigh ? "Rayleigh time"
                 : r.safe_dt == by_vdw      ? "vdW period"
                                            : "JKR contact period";
  r.explanation = fmt::format(
      "  Rayleigh time of the smallest sphere   {:.4g} s  -> 0.2 x = {:.4g} s\n"
      "  shortest Hertz collision at {:.3g} m/s  {:.4g} s  -> 1/50 = {:.4g} s\n"
      "  vdW oscillation period near h_min      {:.4g} s  -> 1/20 = {:.4g} s\n"
      "{}"
      "  safe time step                         {:.4g} s  (set by the {})",
      r.rayleigh_time, by_rayleigh, r.impact_speed, r.hertz_time, by_hertz, r.vdw_period,
      r.vdw_period > 0.0 ? by_vdw : 0.0,
      r.jkr_period > 0.0
          ? fmt::format("  JKR contact period at zero load      {:.4g} s  -> 1/50 = {:.4g} s\n",
                        r.jkr_period, by_jkr)
          : "",
      r.safe_dt, r.limited_by);
  return r;
}

double auto_vdw_cutoff(const MaterialParams& m, double r_max, bool floor_vdw,
                       double reference_force, double fraction) {
  const double target = fraction * reference_force;
  auto force = [&](double h) {
    return floor_vdw ? laws::hamaker_sphere_plane(m.hamaker, r_max, h)
                     : laws::hamaker_sphere_sphere(m.hamaker, r_max, r_max, h);
  };
  double lo = m.min_separation, hi = m.min_separation;
  if (force(lo) <= target) return 2.0 * m.min_separation;  // weak adhesion: minimal range
  while (force(hi) > target) hi *= 2.0;
  for (int it = 0; it < 100; ++it) {  // bisection on the monotone force
    const double mid = 0.5 * (lo + hi);
    (force(mid) > target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace finepack
