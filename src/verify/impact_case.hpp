// Two-body impacts as explicit-particle cases: a pair of spheres approaching
// head-on along x, or a sphere falling on the floor (optionally with a
// tangential velocity), gravity and vdW off; and what the trace says about
// the collision afterwards.
#pragma once

#include <string>

#include "laws/material.hpp"
#include "verify/list_case.hpp"
#include "verify/measure.hpp"

namespace finepack::verify {

struct Impact {
  double r1 = 25e-6;        // m
  double r2 = 25e-6;        // m; 0: the floor
  double speed = 0.1;       // relative normal approach speed, m/s
  double tangential = 0.0;  // floor only: tangential speed of the centre (along x), m/s
  bool damping = false;     // the viscous part of eq. 5
  bool friction = false;    // the Mindlin-Deresiewicz law
  double lead = 0.1;        // flight before contact, in Hertz collision times
  double lead_steps = 0.0;  // and this many steps more (explicit dt only)
  [[nodiscard]] bool floor() const { return r2 <= 0.0; }
};

// The case file of the impact, with the time step left to the engine
// (run.dt = "auto": 1/50 of the shortest Hertz collision, as for any case)
// unless `dt` > 0. Contact starts after `lead` collision times (+ lead_steps dt).
ListCase impact_case(const std::string& name, const Impact& imp, double dt = 0.0);

struct ImpactResult {
  ContactWindow contact;
  double approach = 0.0;    // normal approach speed before, m/s
  double rebound = 0.0;     // normal separation speed after, m/s
  double vt = 0.0;          // floor: tangential centre velocity after, m/s
  double omega = 0.0;       // floor: spin about y after (positive rolls along +x), rad/s
  double dt = 0.0;          // s
  double separation = 0.0;  // gap at the last sample, m (convergence test)
};
ImpactResult measure_impact(const TracedRun& run, const Impact& imp);

// The paper's material (docs/PHYSICS.md section 6), which every case uses.
laws::Material paper_material();

}  // namespace finepack::verify
