// One contact at a time: the laws of src/laws composed for one sphere pair
// and for a sphere and the floor. The per-pair reference (force_field.cpp)
// uses both, the stepping path the floor's; the stepping kernel
// (contact_kernel.hpp) runs the pair's composition over a block of pairs,
// stage by stage in loops of its own, in the same order: each pair's terms
// are the same bits on both paths.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/vec3.hpp"
#include "laws/hamaker.hpp"
#include "laws/hertz.hpp"
#include "laws/jkr.hpp"
#include "laws/material.hpp"
#include "laws/mindlin.hpp"
#include "laws/pair_frame.hpp"
#include "laws/rolling.hpp"

namespace finepack {

// The contact laws' constants, a switched-off law as a zero factor, so that
// no path branches on the switches.
struct ContactConstants {
  double modulus;   // E, or 0 with the normal law off
  double gamma;     // damping time, or 0 with damping off
  double slip;      // shear_max / xi_n
  double mu;        // sliding friction, or 0 with the tangential law off
  bool tangential;  // keep a tangential shear
  double dt;        // s, the time over which the shear advances
  double reach;     // m, the vdW cut-off beyond touching (0 without vdW)
  double h_min;     // m
  double hamaker;   // H, J
  double e_star;    // E* = E / 2, Pa (JKR)
  double w;         // work of adhesion, J/m^2 (JKR)
};

// The parts of a contact model that change the stepping path's code, one
// choice each: the normal law (Hertz or JKR), the cohesion (Hamaker's vdW or
// none) and the rolling friction's mode. The stepping path is instantiated
// once per combination (ForceField::compute_and_kick); the other choices
// (a law switched off, the floor's vdW) are zero factors or flags at run time.
struct ContactParts {
  bool jkr = false;               // normal: JKR adhesion, else Hertz
  bool hamaker = false;           // cohesion: Hamaker's vdW attraction
  bool relative_rolling = false;  // rolling: relative spin, else absolute (or off)
};

inline ContactConstants contact_constants(const MaterialParams& m, const LawSwitches& laws,
                                          double history_dt, double reach) {
  return {laws.normal ? m.contact_modulus() : 0.0,
          laws.damping ? m.damping : 0.0,
          m.slip_ratio(),
          laws.tangential ? m.friction : 0.0,
          laws.tangential,
          history_dt,
          reach,
          m.min_separation,
          m.hamaker,
          laws::jkr_modulus(m.contact_modulus()),
          m.work_of_adhesion};
}

namespace contact {

// Whether a pair (or a sphere and the floor) is in contact: Hertz's contact
// is the surfaces' overlap; JKR's also holds at a negative overlap, down to
// its break overlap, once it has formed (was_touching: in contact last step).
template <bool kJkr>
inline bool in_contact(const ContactConstants& c, double overlap, double r_eff, bool was_touching) {
  if constexpr (kJkr) {
    return laws::touching(overlap) ||
           (was_touching && overlap > laws::jkr_break_overlap(c.e_star, r_eff, c.w));
  } else {
    return laws::touching(overlap);
  }
}

// The normal law's terms for one contact (all zero out of contact).
struct NormalTerms {
  double force;         // N, along n (positive pushes apart; JKR's may pull)
  double load;          // N, >= 0: the normal load that friction and rolling resistance scale with
  double slip_overlap;  // m: Mindlin's shear_max is slip_ratio times this
  bool clamped;         // Hertz: damping would have made the force attractive
  double adhesion;      // N, JKR's adhesive term sqrt(8 pi w E* a^3) inside `force` (0 for Hertz)
};

// vn: the normal relative velocity of the contact point (negative approaching).
// Hertz: Fn = E sqrt(R* xi) ((2/3) xi - gamma vn), clamped at zero; its load
// is Fn and its slip overlap xi. JKR: the elastic force at the contact
// radius a (laws/jkr.hpp) with the same damping, gamma E a vn (E a is
// Hertz's stiffness at the same contact radius), not clamped; its load is
// |F_elastic + 2 F_pull-off| (as LAMMPS' granular jkr) and its slip overlap a^2/R*
// (the overlap Hertz would have at the contact radius a).
template <bool kJkr>
inline NormalTerms normal_terms(const ContactConstants& c, bool touching, double overlap,
                                double r_eff, double vn) {
  if constexpr (kJkr) {
    const double a = touching ? laws::jkr_contact_radius(c.e_star, r_eff, c.w, overlap) : 0.0;
    const double elastic = touching ? laws::jkr_elastic_force(c.e_star, r_eff, c.w, a) : 0.0;
    const double load = std::fabs(elastic + 2.0 * laws::jkr_pull_off_force(r_eff, c.w));
    const double adhesion = touching ? laws::jkr_adhesive_force(c.e_star, c.w, a) : 0.0;
    return {elastic - c.gamma * c.modulus * a * vn, touching ? load : 0.0, a * a / r_eff, false,
            adhesion};
  } else {
    const double ov = touching ? overlap : 0.0;
    const double raw = laws::hertz_force(c.modulus, r_eff, ov, vn, c.gamma);
    const double force = laws::clamp_repulsive(raw);
    return {force, force, ov, touching && raw < 0.0, 0.0};
  }
}

// A sphere pair in range (touching or inside the vdW cut-off).
struct PairTerms {
  Vec3 n;           // unit normal, from j to i
  double overlap;   // m, R_i + R_j - r (negative: apart)
  double fn;        // N, the normal contact force along n (0 apart; JKR's may be negative)
  double load;      // N, the normal load of friction and rolling (|Fn| for Hertz)
  double f_vdw;     // N, the Hamaker attraction's magnitude (0 out of its range)
  double adhesion;  // N, JKR's adhesive term inside fn (0 for Hertz and apart)
  Vec3 ft;          // N, tangential force on i
  Vec3 force;       // N, the whole force on i (on j: -force)
  Vec3 arm;         // torque on i is R_i arm, on j R_j arm
  Vec3 shear;       // the new tangential displacement (0 apart)
  bool touching, in_vdw, clamped, sliding;
};

// d: x_i - x_j (minimum image); dv: v_i - v_j; cw: R_i w_i + R_j w_j;
// shear: the stored tangential displacement; was_touching: in contact last
// step. vdw: the Hamaker law acts.
template <bool kJkr>
inline PairTerms pair_terms(const ContactConstants& c, bool vdw, const Vec3& d, double ri,
                            double rj, const Vec3& dv, const Vec3& cw, const Vec3& shear,
                            bool was_touching) {
  PairTerms out{};
  // The frame.
  const double touch = ri + rj;
  const double r = norm(d);
  const double old2 = norm2(shear);
  const laws::PairReciprocals inv = laws::pair_reciprocals(r, touch, old2);
  const Vec3 n = d * inv.inv_r;
  out.n = n;
  out.overlap = touch - r;
  const double r_eff = laws::effective_radius(ri, rj, r, inv.inv_r_touch);
  out.touching = in_contact<kJkr>(c, out.overlap, r_eff, was_touching);

  // The normal law, then Mindlin's (laws/mindlin.hpp): the contact point's
  // velocity of i relative to j is v_ij - (R_i w_i + R_j w_j) x n.
  const Vec3 u = dv - cross(cw, n);
  const double vn = dot(u, n);
  const NormalTerms normal = normal_terms<kJkr>(c, out.touching, out.overlap, r_eff, vn);
  out.fn = normal.force;
  out.load = normal.load;
  out.clamped = normal.clamped;
  out.adhesion = normal.adhesion;
  Vec3 next_shear = laws::rotate_into_plane(shear, n, inv.inv_old2);
  bool sliding = false;
  out.ft = laws::advance_and_force(next_shear, u - vn * n, c.dt, c.slip * normal.slip_overlap, c.mu,
                                   normal.load, sliding);
  const bool keep_shear = out.touching && c.tangential;
  out.sliding = keep_shear && sliding;
  out.shear = keep_shear ? next_shear : Vec3{};
  double f_normal = normal.force;
  if (vdw) {
    out.in_vdw = laws::in_vdw_range(-out.overlap, c.reach);
    out.f_vdw = out.in_vdw ? laws::hamaker_sphere_sphere(c.hamaker, ri, rj,
                                                         laws::vdw_gap(-out.overlap, c.h_min))
                           : 0.0;
    f_normal -= out.f_vdw;
  }
  out.force = f_normal * n + out.ft;
  out.arm = cross(out.ft, n);  // ft x n = (-n) x ft, docs/PHYSICS.md eq. 12
  return out;
}

// Everything the floor (a partner of infinite radius and mass at z = 0) does
// to one sphere.
struct FloorTerms {
  Vec3 force;            // N, contact + vdW
  Vec3 torque;           // N m, tangential and (relative mode) rolling
  double fn = 0.0;       // N, the normal load, for the sphere's rolling friction
  double overlap = 0.0;  // m, -gap
  Vec3 normal_force, tangential_force, vdw_force;  // N, for pair records
  double adhesion = 0.0;  // N, JKR's adhesive term inside normal_force (pulls down)
  bool touching = false, in_vdw_range = false, clamped = false, sliding = false;
};

struct FloorInput {
  ContactConstants c;
  bool vdw;  // the floor's Hamaker attraction acts
  bool relative_roll;
  double mu_r, dt;  // rolling friction, the step (relative mode)
};

// The pair's composition with an infinite partner: n = up, R* = R, no
// partner spin; the shear (which stays in the floor's plane) is turned
// and advanced as a pair's.
template <bool kJkr>
inline FloorTerms floor_interaction(const FloorInput& in, const Vec3& x, const Vec3& v,
                                    const Vec3& w, double r, double inertia, Vec3& shear,
                                    std::uint8_t& touching) {
  const ContactConstants& c = in.c;
  FloorTerms out;
  const double gap = x.z - r;
  const Vec3 up{0.0, 0.0, 1.0};
  out.overlap = -gap;
  if (in_contact<kJkr>(c, out.overlap, r, touching != 0)) {
    const Vec3 u = v - r * cross(w, up);
    const double vn = dot(u, up);
    const NormalTerms normal = normal_terms<kJkr>(c, true, out.overlap, r, vn);
    Vec3 ft{};
    if (c.tangential) {
      shear = laws::rotate_into_plane(shear, up);
      ft = laws::advance_and_force(shear, u - vn * up, c.dt, c.slip * normal.slip_overlap, c.mu,
                                   normal.load, out.sliding);
    }
    touching = 1;
    out.touching = true;
    out.normal_force = normal.force * up;
    out.tangential_force = ft;
    out.force = out.normal_force + ft;
    out.torque = r * cross(ft, up);
    out.fn = normal.load;
    out.clamped = normal.clamped;
    out.adhesion = normal.adhesion;
    if (in.relative_roll) {  // the floor does not spin: w_rel = w
      out.torque -= r * laws::relative_rolling_per_radius(in.mu_r, normal.load, in.dt, w, r,
                                                          inertia, 0.0, 0.0);
    }
  } else if (touching) {
    touching = 0;
    shear = Vec3{};
  }
  if (in.vdw && laws::in_vdw_range(gap, c.reach)) {
    out.vdw_force = up * -laws::hamaker_sphere_plane(c.hamaker, r, laws::vdw_gap(gap, c.h_min));
    out.force += out.vdw_force;
    out.in_vdw_range = true;
  }
  return out;
}

}  // namespace contact
}  // namespace finepack
