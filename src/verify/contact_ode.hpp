// Independent high-accuracy integrations of the model's two-body equations,
// the references for the tests that have no closed form: classical RK4 with
// steps 100-1000 times finer than the engine's, on the 1-D normal equation
//
//   m* xi'' = -max(0, (2/3) E sqrt(R) xi^1.5 + gamma E sqrt(R xi) xi') + F_vdw(gap)
//
// (docs/PHYSICS.md sections 2 and 4; xi > 0 in contact, xi' > 0 approaching), and on
// the oblique impact of a sphere on the floor with the Mindlin-Deresiewicz
// law (section 3). Each returns the step it used, so callers can halve it and
// report the reference's own error.
#pragma once

#include "laws/material.hpp"
#include "verify/theory.hpp"

namespace finepack::verify {

// The normal interaction of two spheres (r2 > 0) or a sphere and the floor
// (r2 = 0), as docs/PHYSICS.md states it.
struct NormalModel {
  double modulus = 0.0;  // E = Y/(1 - sigma^2)
  double gamma = 0.0;    // damping time, s (0: elastic)
  bool clamp = true;     // the contact force never pulls (docs/PHYSICS.md section 2)
  double r1 = 0.0, r2 = 0.0, density = 0.0;
  double hamaker = 0.0;  // 0: no vdW
  double h_min = 0.0, h_cut = 0.0;

  [[nodiscard]] theory::Collision collision() const;
  // Repulsive contact force (N) at overlap xi > 0 and approach rate xi_dot.
  [[nodiscard]] double contact_force(double xi, double xi_dot) const;
  // Attractive vdW force (N) at surface gap h (any sign: h < h_min uses h_min).
  [[nodiscard]] double attraction(double h) const;
  // The vdW work from the cut-off to touching, int_0^h_cut F(max(h, h_min)) dh.
  [[nodiscard]] double adhesion_work() const;
};

// Normal restitution of a collision at approach speed v (no vdW): the
// separation speed over v when the contact force ends (at xi = 0, or earlier
// when the clamp lets go). `steps` per Hertz collision time.
double ode_restitution(const NormalModel& m, double v, int steps = 40000);

// An approach from the cut-off gap at speed v, with vdW and damping: whether
// the pair escapes (reaches the cut-off again moving apart) and, if it left
// contact, its speed at leaving (gap 0). `dt` is the RK4 step.
struct CaptureOutcome {
  bool escaped = false;
  bool left_contact = false;
  double exit_speed = 0.0;  // m/s, at gap 0 moving apart
};
CaptureOutcome ode_capture(const NormalModel& m, double v, double dt);
// A step that resolves contact and the vdW well at speed v.
double capture_step(const NormalModel& m, double v);

// Time for a pair released at rest at gap h0 (< h_cut) to close the gap to
// h (h_min <= h <= h0), by quadrature of the energy, m* h'^2 / 2 = W(h0) - W(h).
double vdw_time_to_gap(const NormalModel& m, double h0, double h);
// ... and to touch (gap 0): the quadrature to h_min, then a constant force
// F(h_min) over the last h_min (docs/PHYSICS.md section 4, h = max(h, h_min)).
double vdw_time_to_contact(const NormalModel& m, double h0);

// Oblique impact of a sphere (radius r, no spin) on the floor at normal
// speed vn and tangential speed vt; the rebound state.
struct ObliqueRebound {
  double vt = 0.0;             // tangential velocity of the centre, m/s
  double omega = 0.0;          // spin about the axis n x t (positive: rolling forward), rad/s
  double vn = 0.0;             // normal rebound speed, m/s
  double slip = 0.0;           // tangential velocity of the contact point, vt - R omega
  double impulse_ratio = 0.0;  // |tangential impulse| / normal impulse
};
ObliqueRebound ode_oblique_floor(const laws::Material& mat, bool damping, double r, double vn,
                                 double vt, int steps = 20000);

}  // namespace finepack::verify
