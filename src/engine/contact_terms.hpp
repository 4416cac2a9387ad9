// Per-contact pieces shared by the two force evaluations (the per-pair
// reference in force_field.cpp and the blocked stepping kernel in
// force_pipeline.cpp): one touching contact, the relative-rolling torque and
// the whole sphere-floor interaction.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/vec3.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"
#include "laws/material.hpp"
#include "laws/mindlin.hpp"

namespace finepack::contact {

struct ContactResult {
  double fn = 0.0;  // |Fn|, N
  Vec3 ft;          // tangential force on i, N
  bool clamped = false;
  bool sliding = false;
};

// Normal and tangential contact force on i for one touching pair; the floor
// is the same call with an infinite partner (r_eff = R_i, no partner spin).
// v_contact: velocity of i's contact point relative to j's; shear: history.
inline ContactResult contact_force(const MaterialParams& m, const LawSwitches& laws, double modulus,
                                   double overlap, double r_eff, const Vec3& n,
                                   const Vec3& v_contact, Vec3& shear, double history_dt) {
  ContactResult out;
  if (laws.normal) {
    const laws::NormalForce nf = laws::hertz_normal(modulus, r_eff, overlap, dot(v_contact, n),
                                                    laws.damping ? m.damping : 0.0);
    out.fn = nf.magnitude;
    out.clamped = nf.clamped;
  }
  if (laws.tangential) {
    const Vec3 v_t = v_contact - dot(v_contact, n) * n;
    const double xi_max = m.slip_ratio() * overlap;
    shear = laws::advance_displacement(shear, n, v_t, history_dt, xi_max);
    out.ft = laws::mindlin_force(m.friction, out.fn, shear, xi_max);
    out.sliding = norm2(shear) >= xi_max * xi_max * (1.0 - 1e-12);
  }
  return out;
}

// Relative-rolling option: torque on i from one contact, scaled so that the
// pair's relative spin is not reversed within one step.
inline void relative_rolling(const MaterialParams& m, double fn, double dt, const Vec3& w_rel,
                             double ri, double ii, double rj, double ij, Vec3& on_i, Vec3& on_j) {
  const double w = norm(w_rel);
  if (w == 0.0 || fn <= 0.0) return;
  const double ti = m.rolling_friction * ri * fn;
  const double tj = m.rolling_friction * rj * fn;
  const double spin_change = dt * (ti / ii + (ij > 0.0 ? tj / ij : 0.0));
  const double scale = spin_change > w ? w / spin_change : 1.0;
  const Vec3 u = w_rel / w;
  on_i = u * (-ti * scale);
  on_j = u * (tj * scale);
}

// Everything the floor (a partner of infinite radius and mass at z = 0) does
// to one sphere.
struct FloorTerms {
  Vec3 force;       // N, contact + vdW
  Vec3 torque;      // N m, tangential and (relative mode) rolling
  double fn = 0.0;  // |Fn|, N, for the sphere's rolling friction
  double overlap = 0.0;  // m, -gap
  Vec3 normal_force, tangential_force, vdw_force;  // N, for pair records
  bool touching = false, in_vdw_range = false, clamped = false, sliding = false;
};

struct FloorInput {
  const MaterialParams& m;
  const LawSwitches& laws;
  double modulus, reach, dt, history_dt;
  bool relative_roll;
};

inline FloorTerms floor_interaction(const FloorInput& in, const Vec3& x, const Vec3& v,
                                    const Vec3& w, double r, double inertia, Vec3& shear,
                                    std::uint8_t& touching) {
  FloorTerms out;
  const double gap = x.z - r;
  const Vec3 up{0.0, 0.0, 1.0};
  out.overlap = -gap;
  if (gap < 0.0) {
    const Vec3 v_contact = v - r * cross(w, up);
    const ContactResult c =
        contact_force(in.m, in.laws, in.modulus, -gap, r, up, v_contact, shear, in.history_dt);
    touching = 1;
    out.touching = true;
    out.normal_force = c.fn * up;
    out.tangential_force = c.ft;
    out.force = out.normal_force + c.ft;
    out.torque = r * cross(-up, c.ft);
    out.fn = c.fn;
    out.clamped = c.clamped;
    out.sliding = c.sliding;
    if (in.relative_roll) {  // the floor does not spin: w_rel = w_i
      Vec3 on_i{}, unused{};
      relative_rolling(in.m, c.fn, in.dt, w, r, inertia, 0.0, 0.0, on_i, unused);
      out.torque += on_i;
    }
  } else if (touching) {
    touching = 0;
    shear = Vec3{};
  }
  if (in.laws.vdw && in.laws.vdw_floor && gap < in.reach) {
    out.vdw_force = up * -laws::hamaker_sphere_plane(in.m.hamaker, r, std::max(gap, in.m.min_separation));
    out.force += out.vdw_force;
    out.in_vdw_range = true;
  }
  return out;
}

}  // namespace finepack::contact
