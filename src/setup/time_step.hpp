// The safe time step (docs/PHYSICS.md section 7): the smallest of a fraction of the
// Rayleigh time, of the Hertz collision time of the most unequal collision at
// the largest expected impact speed, and of the vdW oscillation period near
// h_min. Also the automatic vdW cut-off (docs/PHYSICS.md section 4).
#pragma once

#include <string>

#include "laws/material.hpp"

namespace finepack {

struct TimeStepInputs {
  double r_min = 0.0;         // m
  double r_max = 0.0;         // m
  double impact_speed = 0.0;  // m/s, largest expected
  bool floor = true;
};

struct TimeStepReport {
  double rayleigh_time = 0.0;  // s, of the smallest sphere
  double hertz_time = 0.0;     // s, shortest collision duration
  double vdw_period = 0.0;     // s, 0 when vdW is off
  double jkr_period = 0.0;     // s, 0 without JKR
  double impact_speed = 0.0;   // m/s
  double safe_dt = 0.0;        // s
  std::string limited_by;      // which of them set it
  std::string explanation;     // several lines for `finepack info`
};

// Fractions applied: dt <= 0.2 T_Rayleigh, t_Hertz / 50, T_vdW / 20, and with
// JKR T_JKR / 50, the period of the smallest pair's contact at zero load.
TimeStepReport safe_time_step(const MaterialParams& m, const LawSwitches& laws,
                              const TimeStepInputs& in);

// Hertz collision duration of two spheres with effective radius r_eff and
// effective mass m_eff at normal impact speed v (Johnson 1985):
// 2.868 (m_eff^2 / (r_eff E*^2 v))^{1/5} with E* = E/2 for eq. 5.
double hertz_collision_time(double modulus, double r_eff, double m_eff, double v);

// The gap beyond which the Hamaker force of the strongest pair (the largest
// spheres, or the largest sphere and the floor) falls below `fraction` of
// `reference_force` (N).
double auto_vdw_cutoff(const MaterialParams& m, double r_max, bool floor_vdw,
                       double reference_force, double fraction = 1e-3);

}  // namespace finepack
