// The one evaluator of a contact model (docs/PHYSICS.md sections 2-5): a
// sphere pair's terms, and a sphere's with a wall (a partner of infinite
// radius and mass), in four stages over lanes L (core/lanes.hpp):
//
//   1. frame: the normal, the overlap, R*, and whether the pair is in
//      contact (the normal part's test, with its history where it has one);
//   2. normal_and_turn: the normal part's terms, the cohesion part's
//      attraction, and Mindlin's shear turned into the tangent plane and
//      advanced (laws/mindlin.hpp stages 1-2);
//   3. cap: Mindlin's cap at shear_max;
//   4. outputs: Mindlin's force, the pair's force on i, its torque arm and
//      the new shear.
//
// The stepping kernel (engine/contact_kernel.hpp) runs each stage over a
// block of pairs in a loop of its own, one pair per SIMD lane; the
// reference (pair(), for one pair) and the walls (wall()) run them one
// after the other. The arithmetic is the same source in the same order, so
// every path gives the same bits (tests/test_force_pipeline.cpp).
#pragma once

#include <cstdint>

#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "laws/mindlin.hpp"
#include "laws/pair_frame.hpp"
#include "laws/rolling.hpp"
#include "model/contact_model.hpp"

namespace finepack::model {

template <class L>
using MaskOf = decltype(lanes::less(L{}, L{}));

// Stage 1's results.
template <class L>
struct Frame {
  Vec3T<L> n;         // unit normal, from j to i (the wall's normal)
  L r;                // m, centre distance (a wall: unused)
  L overlap;          // m, R_i + R_j - r (a wall: R - gap); negative apart
  L r_eff;            // m, R*
  L inv_old2;         // 1 / |shear|^2 of the stored shear (any value where it is 0)
  MaskOf<L> contact;  // in contact: touching, or held by the normal part's history
};

// Stage 2's results.
template <class L>
struct Loads {
  Vec3T<L> shear;      // the stored shear turned and advanced, not yet capped
  L shear_max;         // m, Mindlin's cap
  L load;              // N, >= 0: friction's and rolling friction's normal load
  L normal_force;      // N, the normal part's force along n (0 apart; an adhesive law's may pull)
  L attraction;        // N, the cohesion part's, along -n (0 out of its range)
  L net_normal;        // N, along n: normal_force less attraction
  L adhesion;          // N, an adhesive normal law's pull inside normal_force
  MaskOf<L> clamped;   // damping would have made the contact attractive
  MaskOf<L> attracts;  // inside the cohesion part's range
  MaskOf<L> steep;     // the turn's tilt needs the exact form (series pass only)
};

// Stage 3's results.
template <class L>
struct Cap {
  laws::ShearCapT<L> cap;
  MaskOf<L> keep_shear;  // a contact that keeps a tangential history
  MaskOf<L> sliding;     // at the Coulomb limit
};

// Stage 4's results.
template <class L>
struct Outputs {
  Vec3T<L> force;       // N, the whole force on i (on j: -force)
  Vec3T<L> arm;         // torque on i is R_i arm, on j R_j arm
  Vec3T<L> tangential;  // N, Mindlin's force on i
  Vec3T<L> shear;       // the new stored shear (0 out of contact)
};

// Everything one pair's evaluation gives (the reference, the outputs).
struct PairTerms {
  Vec3 n;               // unit normal, from j to i
  double overlap;       // m, R_i + R_j - r (negative: apart)
  double normal_force;  // N, along n (0 apart; an adhesive law's may be negative)
  double load;          // N, friction's and rolling friction's normal load
  double attraction;    // N, the cohesion part's, along -n
  double adhesion;      // N, an adhesive normal law's pull inside normal_force
  Vec3 tangential;      // N, on i
  Vec3 force;           // N, the whole force on i (on j: -force)
  Vec3 arm;             // torque on i is R_i arm, on j R_j arm
  Vec3 shear;           // the new shear (0 apart)
  bool contact, attracts, clamped, sliding;
};

// Everything a wall does to one sphere.
struct WallTerms {
  Vec3 force;            // N, contact + attraction
  Vec3 torque;           // N m, tangential and (relative mode) rolling
  double load = 0.0;     // N, the normal load, for the sphere's rolling friction
  double overlap = 0.0;  // m, R - gap
  Vec3 normal_force, tangential_force, attraction_force;  // N, for pair records
  double adhesion = 0.0;  // N, an adhesive normal law's pull inside normal_force
  bool contact = false, attracts = false, clamped = false, sliding = false;
};

template <class Model>
struct PairEvaluator {
  using Constants = typename Model::Constants;
  using Normal = typename Model::Normal;
  using Cohesion = typename Model::Cohesion;

  // Stage 1 for a sphere pair: d = x_i - x_j (minimum image), the radii,
  // old2 = |stored shear|^2, and whether the pair was in contact last step.
  template <class L>
  static Frame<L> frame(const Constants& c, const Vec3T<L>& d, L ri, L rj, L old2,
                        MaskOf<L> was_contact) {
    const L touch = ri + rj;
    const L r = lanes::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    const laws::PairReciprocals<L> inv = laws::pair_reciprocals(r, touch, old2);
    Frame<L> f;
    f.n = d * inv.inv_r;
    f.r = r;
    f.overlap = touch - r;
    f.r_eff = laws::effective_radius(ri, rj, r, inv.inv_r_touch);
    f.inv_old2 = inv.inv_old2;
    f.contact = Normal::in_contact(c.normal, f.overlap, f.r_eff, was_contact);
    return f;
  }

  // Stage 2: dv = v_i - v_j, cw = R_i w_i + R_j w_j (for a wall R w), the
  // stored shear and old2 = its |.|^2. With kExactTilt false only the
  // turn's series form (the kernel's first pass: `steep` marks the pairs
  // that need the exact one).
  template <bool kExactTilt, class L>
  static Loads<L> normal_and_turn(const Constants& c, const Frame<L>& f, L ri, L rj,
                                  const Vec3T<L>& dv, const Vec3T<L>& cw, const Vec3T<L>& shear,
                                  L old2) {
    // The contact point's velocity of i relative to j: v_ij - (R_i w_i + R_j w_j) x n.
    const Vec3T<L> u = dv - cross(cw, f.n);
    const L vn = dot(u, f.n);
    const laws::NormalTerms<L> normal = Normal::terms(c.normal, f.contact, f.overlap, f.r_eff, vn);
    Loads<L> out;
    out.shear = turn<kExactTilt>(shear, f.n, f.inv_old2, old2, out.steep) +
                (u - vn * f.n) * lanes::broadcast(c.tangential.dt, vn);
    out.shear_max = c.tangential.slip * normal.slip_overlap;
    out.load = normal.load;
    out.normal_force = normal.force;
    out.adhesion = normal.adhesion;
    out.clamped = normal.clamped;
    const laws::Attraction<L> pull = Cohesion::pair(c.cohesion, ri, rj, -f.overlap);
    out.attraction = pull.force;
    out.attracts = pull.in_range;
    if constexpr (Cohesion::kActsAtDistance) {
      out.net_normal = normal.force - pull.force;
    } else {
      out.net_normal = normal.force;
    }
    return out;
  }

  // Stage 3, for the advanced shear; keep_shear: a contact that keeps a
  // tangential history (in contact, with forces.tangential on).
  template <class L>
  static Cap<L> cap(const Vec3T<L>& shear, L shear_max, MaskOf<L> keep_shear) {
    const L len2 = shear.x * shear.x + shear.y * shear.y + shear.z * shear.z;
    Cap<L> out;
    out.cap = laws::cap_shear(len2, shear_max);
    out.keep_shear = keep_shear;
    out.sliding = lanes::both(keep_shear, laws::sliding(len2, shear_max));
    return out;
  }

  // Stage 4: the advanced shear, stage 3's cap, the load and net normal
  // force, the normal; keep_shear as stage 3 gave it.
  template <class L>
  static Outputs<L> outputs(const Constants& c, const Vec3T<L>& advanced,
                            const laws::ShearCapT<L>& cap, L load, L net_normal, const Vec3T<L>& n,
                            MaskOf<L> keep_shear) {
    const Vec3T<L> shear = advanced * cap.scale;
    const L ft_scale = laws::mindlin_factor(c.tangential.mu, load, cap);
    Outputs<L> out;
    out.tangential = shear * ft_scale;
    out.shear = select(keep_shear, shear, Vec3T<L>{});
    out.force = net_normal * n + out.tangential;
    out.arm = cross(out.tangential, n);  // ft x n = (-n) x ft, docs/PHYSICS.md eq. 12
    return out;
  }

  // The four stages for one sphere pair (the reference path).
  static PairTerms pair(const Constants& c, const Vec3& d, double ri, double rj, const Vec3& dv,
                        const Vec3& cw, const Vec3& shear, bool was_contact) {
    const double old2 = norm2(shear);
    const Frame<double> f = frame(c, d, ri, rj, old2, was_contact);
    const Loads<double> loads = normal_and_turn<true>(c, f, ri, rj, dv, cw, shear, old2);
    const Cap<double> capped =
        cap(loads.shear, loads.shear_max, f.contact && c.tangential.tangential);
    const Outputs<double> o =
        outputs(c, loads.shear, capped.cap, loads.load, loads.net_normal, f.n, capped.keep_shear);
    return {f.n,           f.overlap,        loads.normal_force,
            loads.load,    loads.attraction, loads.adhesion,
            o.tangential,  o.force,          o.arm,
            o.shear,       f.contact,        loads.attracts,
            loads.clamped, capped.sliding};
  }

  // A sphere (velocity v, spin w, radius r, moment of inertia `inertia`)
  // and a wall of unit normal n (pointing to the sphere's side) at surface
  // gap `gap`: the partner of infinite radius and mass, whose surface moves
  // at `wall_v` where the sphere meets it. `shear` and `contact` are the
  // wall contact's history, advanced here. attract: the cohesion part acts
  // on this wall. dt: the step, for a per-contact rolling part's limit.
  static WallTerms wall(const Constants& c, const Vec3& n, double gap, const Vec3& v,
                        const Vec3& wall_v, const Vec3& w, double r, double inertia, double dt,
                        Vec3& shear, std::uint8_t& contact, bool attract) {
    WallTerms out;
    out.overlap = -gap;
    const double old2 = norm2(shear);
    if (Normal::in_contact(c.normal, out.overlap, r, contact != 0)) {
      const Vec3 u = (v - wall_v) - r * cross(w, n);
      const double vn = dot(u, n);
      const laws::NormalTerms<double> normal = Normal::terms(c.normal, true, out.overlap, r, vn);
      Vec3 ft{};
      if (c.tangential.tangential) {
        bool steep = false;
        const Vec3 advanced = turn<true>(shear, n, old2 > 0.0 ? 1.0 / old2 : 0.0, old2, steep) +
                              (u - vn * n) * c.tangential.dt;
        const double len2 = norm2(advanced);
        const laws::ShearCap sc = laws::cap_shear(len2, c.tangential.slip * normal.slip_overlap);
        out.sliding = laws::sliding(len2, c.tangential.slip * normal.slip_overlap);
        shear = advanced * sc.scale;
        ft = shear * laws::mindlin_factor(c.tangential.mu, normal.load, sc);
      }
      contact = 1;
      out.contact = true;
      out.normal_force = normal.force * n;
      out.tangential_force = ft;
      out.force = out.normal_force + ft;
      out.torque = r * cross(ft, n);
      out.load = normal.load;
      out.clamped = normal.clamped;
      out.adhesion = normal.adhesion;
      if constexpr (Model::Rolling::kPerContact) {  // against the sphere's own spin: w_rel = w
        out.torque -= r * laws::relative_rolling_per_radius(c.rolling.mu_r, normal.load, dt, w, r,
                                                            inertia, 0.0, 0.0);
      }
    } else if (contact) {
      contact = 0;
      shear = Vec3{};
    }
    if (attract) {
      const laws::Attraction<double> pull = Cohesion::wall(c.cohesion, r, gap);
      if (pull.in_range) {
        out.attraction_force = n * -pull.force;
        out.force += out.attraction_force;
        out.attracts = true;
      }
    }
    return out;
  }

 private:
  // Mindlin's stage 1: the stored shear turned into the plane of n, its
  // length kept (laws/mindlin.hpp). `steep`: the tilt needs the exact form.
  template <bool kExactTilt, class L>
  static Vec3T<L> turn(const Vec3T<L>& shear, const Vec3T<L>& n, L inv_old2, L old2,
                       MaskOf<L>& steep) {
    const L sn = dot(shear, n);
    const Vec3T<L> t = shear - sn * n;
    const L c_tilt = sn * sn * inv_old2;
    L keep;
    if constexpr (kExactTilt) {
      keep = laws::keep_length(c_tilt, old2);
      steep = MaskOf<L>{};
    } else {
      keep = lanes::select(lanes::less(L{}, old2), laws::keep_length_series(c_tilt), L{});
      steep = lanes::at_least(c_tilt, lanes::broadcast(laws::kTiltSeries, c_tilt));
    }
    return t * keep;
  }
};

}  // namespace finepack::model
