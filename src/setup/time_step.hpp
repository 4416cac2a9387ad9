// The safe time step (docs/PHYSICS.md section 7): the smallest of a fraction
// of the Rayleigh time and of the time scales the contact model's parts
// set (laws/part.hpp): Hertz's collision time of the most unequal
// collision at the largest expected impact speed, the vdW oscillation
// period near h_min, JKR's contact period. Also the automatic vdW cut-off
// (docs/PHYSICS.md section 4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "laws/material.hpp"
#include "laws/part.hpp"
#include "laws/switches.hpp"
#include "model/contact_model.hpp"
#include "model/materials.hpp"

namespace finepack {

struct TimeStepInputs {
  double r_min = 0.0;         // m
  double r_max = 0.0;         // m
  double impact_speed = 0.0;  // m/s, largest expected
  bool floor = true;
  std::vector<std::uint16_t> sphere_materials{0};  // the materials spheres are made of
};

struct TimeStepReport {
  double rayleigh_time = 0.0;  // s, of the smallest sphere
  double impact_speed = 0.0;   // m/s, with the attraction's capture speed
  laws::TimeScales scales;     // each part's, at the pairs that set it
  double safe_dt = 0.0;        // s
  std::string limited_by;      // which of them set it
  std::string explanation;     // several lines for `finepack info`
};

// dt <= 0.2 T_Rayleigh and each part's period / its steps: t_Hertz / 50,
// T_vdW / 20, T_JKR / 50.
TimeStepReport safe_time_step(const model::MaterialSet& materials, const laws::LawSwitches& laws,
                              const model::Reaches& reaches, const TimeStepInputs& in);

// The gap beyond which the Hamaker force of the strongest pair (the largest
// spheres, or the largest sphere and the floor) falls below `fraction` of
// `reference_force` (N), with Hamaker constant `hamaker` and minimum
// separation h_min.
double auto_vdw_cutoff(double hamaker, double h_min, double r_max, bool floor_vdw,
                       double reference_force, double fraction = 1e-3);

}  // namespace finepack
