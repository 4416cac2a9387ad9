#include "engine/force_field.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contact_terms.hpp"
#include "laws/hamaker.hpp"
#include "laws/rolling.hpp"

namespace finepack {
using contact::ContactResult;
using contact::contact_force;
using contact::relative_rolling;

double ForceField::reach() const {
  return s_.laws.vdw ? s_.material.vdw_cutoff : 0.0;
}

ForceStats ForceField::compute(Particles& particles, const Domain& domain, VerletList& list,
                               double history_dt, const PairVisitor* visit) {
  if (visit) return compute_impl<true>(particles, domain, list, history_dt, visit);
  return compute_impl<false>(particles, domain, list, history_dt, nullptr);
}

template <bool kRecord>
ForceStats ForceField::compute_impl(Particles& p, const Domain& domain, VerletList& list,
                                    double history_dt, const PairVisitor* visit) {
  const std::size_t n = p.size();
  // Serial, one row after another: each pair's terms on i go to i's running
  // sum, those on j straight into j's arrays (j's row comes later, so they
  // arrive before it). No scratch per list entry: the reference runs at the
  // start and at output time, and must not raise the run's memory peak.
  // Which of the pipeline's orders the sums take does not matter here: the
  // two agree to rounding (tests/test_force_pipeline.cpp).
  std::vector<double> normal_sum(kRecord ? 0 : n);  // per particle, sum of |Fn| of its contacts
  if constexpr (!kRecord) {
    std::fill(p.force.begin(), p.force.end(), Vec3{});
    std::fill(p.torque.begin(), p.torque.end(), Vec3{});
  }
  const bool relative_roll = s_.laws.rolling && s_.laws.rolling_mode == RollingMode::kRelative;

  const MaterialParams& m = s_.material;
  const LawSwitches& laws = s_.laws;
  const double modulus = m.contact_modulus();
  const double reach = this->reach();
  const double h_min = m.min_separation;
  const double g = laws.gravity ? s_.gravity : 0.0;
  const double dt = s_.dt;
  const contact::FloorInput floor_in{m, laws, modulus, reach, dt, history_dt, relative_roll};

  std::size_t contacts = 0, floor_contacts = 0, vdw_pairs = 0, clamped = 0, sliding = 0;
  double max_overlap_ratio = 0.0;  // a max is order-independent: deterministic

  // Pass 1: each row i sums its own side and adds j's side to j.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.position[i];
    const Vec3 vi = p.velocity[i];
    const Vec3 wi = p.omega[i];
    const double ri = p.radius[i];
    Vec3 f_i{0.0, 0.0, -p.mass[i] * g};
    Vec3 t_i{};
    double fn_i = 0.0;

    for (std::uint32_t k = list.row_begin(i); k < list.row_end(i); ++k) {
      const std::uint32_t j = list.partner(k);
      const double rj = p.radius[j];
      const double touch = ri + rj;
      const Vec3 d = domain.minimum_image(xi - p.position[j]);
      const double r2 = norm2(d);
      const double reach_ij = touch + reach;
      if (r2 >= reach_ij * reach_ij) {
        if constexpr (!kRecord) {
          list.touching[k] = 0;
          list.shear[k] = Vec3{};
        }
        continue;
      }
      const double r = std::sqrt(r2);
      const Vec3 nrm = d / r;
      const double overlap = touch - r;
      Vec3 f_contact{}, f_vdw{}, arm{};
      ContactResult c;
      if (overlap > 0.0) {
        const Vec3 wj = p.omega[j];
        // v_ij + w_i x (-R_i n) - w_j x (R_j n), MODEL.md section 3.
        const Vec3 v_contact = vi - p.velocity[j] - ri * cross(wi, nrm) - rj * cross(wj, nrm);
        Vec3 history = list.shear[k];
        c = contact_force(m, laws, modulus, overlap, ri * rj / touch, nrm, v_contact, history, history_dt);
        if constexpr (!kRecord) {
          list.shear[k] = history;
          list.touching[k] = 1;
        }
        max_overlap_ratio = std::max(max_overlap_ratio, overlap / std::min(ri, rj));
        f_contact = c.fn * nrm + c.ft;
        arm = cross(-nrm, c.ft);  // torque on i is R_i arm, on j R_j arm (eq. 12)
        ++contacts;
        clamped += c.clamped;
        sliding += c.sliding;
        if (relative_roll) {
          Vec3 on_i{}, on_j{};
          relative_rolling(m, c.fn, dt, wi - wj, ri, p.inertia[i], rj, p.inertia[j], on_i, on_j);
          t_i += on_i;
          if constexpr (!kRecord) p.torque[j] += on_j;
        }
      } else if constexpr (!kRecord) {
        list.touching[k] = 0;
        list.shear[k] = Vec3{};
      }
      if (laws.vdw && overlap > -reach) {
        const double h = std::max(-overlap, h_min);
        f_vdw = nrm * -laws::hamaker_sphere_sphere(m.hamaker, ri, rj, h);
        ++vdw_pairs;
      }
      const Vec3 f = f_contact + f_vdw;
      f_i += f;
      t_i += ri * arm;
      fn_i += c.fn;
      if constexpr (kRecord) {
        (*visit)({static_cast<std::uint32_t>(i), j, overlap, c.fn * nrm, c.ft, f_vdw});
      } else {
        p.force[j] -= f;
        p.torque[j] += rj * arm;
        normal_sum[j] += c.fn;
      }
    }

    if (domain.floor) {
      Vec3 floor_history = list.floor_shear[i];
      std::uint8_t floor_touching = list.floor_touching[i];
      const contact::FloorTerms fl = contact::floor_interaction(floor_in, xi, vi, wi, ri, p.inertia[i],
                                                                floor_history, floor_touching);
      if constexpr (!kRecord) {
        list.floor_shear[i] = floor_history;
        list.floor_touching[i] = floor_touching;
      }
      f_i += fl.force;
      t_i += fl.torque;
      fn_i += fl.fn;
      if (fl.touching) {
        ++floor_contacts;
        clamped += fl.clamped;
        sliding += fl.sliding;
        max_overlap_ratio = std::max(max_overlap_ratio, fl.overlap / ri);
      }
      if (fl.in_vdw_range) ++vdw_pairs;
      if constexpr (kRecord) {
        if (fl.touching || norm2(fl.vdw_force) > 0.0) {
          (*visit)({static_cast<std::uint32_t>(i), PairRecord::kFloor, fl.overlap, fl.normal_force,
                    fl.tangential_force, fl.vdw_force});
        }
      }
    }
    if constexpr (!kRecord) {
      p.force[i] += f_i;
      p.torque[i] += t_i;
      normal_sum[i] += fn_i;
    }
  }
  if constexpr (kRecord) return {contacts, floor_contacts, vdw_pairs, clamped, sliding, max_overlap_ratio};

  // Pass 2: rolling friction acts on the total (MODEL.md section 5).
  if (laws.rolling && !relative_roll) {
    for (std::size_t j = 0; j < n; ++j) {
      p.torque[j] += laws::rolling_torque(p.omega[j], m.rolling_friction * p.radius[j] * normal_sum[j],
                                          p.inertia[j], dt);
    }
  }

  return {contacts, floor_contacts, vdw_pairs, clamped, sliding, max_overlap_ratio};
}

}  // namespace finepack
