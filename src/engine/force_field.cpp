#include "engine/force_field.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contact_terms.hpp"
#include "laws/rolling.hpp"

namespace finepack {

double ForceField::reach() const {
  if (s_.laws.normal_law == NormalLaw::kJkr) return s_.material.jkr_reach;
  return s_.laws.vdw ? s_.material.vdw_cutoff : 0.0;
}

ForceStats ForceField::compute(Particles& particles, const Domain& domain, VerletList& list,
                               double history_dt, const PairVisitor* visit) {
  const bool jkr = s_.laws.normal_law == NormalLaw::kJkr;
  if (visit) {
    return jkr ? compute_impl<true, true>(particles, domain, list, history_dt, visit)
               : compute_impl<true, false>(particles, domain, list, history_dt, visit);
  }
  return jkr ? compute_impl<false, true>(particles, domain, list, history_dt, nullptr)
             : compute_impl<false, false>(particles, domain, list, history_dt, nullptr);
}

// One serial pass, in the stepping path's order (force_pipeline.cpp), so
// that the two give the same bits: the pairs in falling entry order, each
// pair's terms added to both particles' sums; then per particle gravity, the
// floor, the sums and rolling friction, in that order. The records of the
// outputs' evaluation go in rising order instead (rows, then each row's
// floor), the order of contacts.csv.
template <bool kRecord, bool kJkr>
ForceStats ForceField::compute_impl(Particles& p, const Domain& domain, VerletList& list,
                                    double history_dt, const PairVisitor* visit) {
  const std::size_t n = p.size();
  const MaterialParams& m = s_.material;
  const LawSwitches& laws = s_.laws;
  const double reach = this->reach();
  const bool relative_roll = laws.rolling && laws.rolling_mode == RollingMode::kRelative;
  const double g = laws.gravity ? s_.gravity : 0.0;
  const double dt = s_.dt;
  const ContactConstants c = contact_constants(m, laws, history_dt, reach);
  const contact::FloorInput floor_in{c, laws.vdw && laws.vdw_floor, relative_roll,
                                     m.rolling_friction, dt};
  // Spheres lower than this interact with the floor (and those that touched it).
  const double floor_reach = laws.vdw && laws.vdw_floor ? reach : 0.0;

  struct Sum {
    Vec3 force, torque;  // N, N m
    double fn = 0.0;     // sum of |Fn|, N
  };
  std::vector<Sum> sums(kRecord ? 0 : n);
  ForceStats stats;

  auto pair = [&](std::size_t i, std::uint32_t k) {
    const std::uint32_t j = list.partner(k);
    const double ri = p.radius[i], rj = p.radius[j];
    const Vec3 d = domain.minimum_image(p.position[i] - p.position[j]);
    const double cut = ri + rj + reach;
    if (!(norm2(d) < cut * cut)) {  // out of range: forget the shear
      if constexpr (!kRecord) {
        list.touching[k] = 0;
        list.shear[k] = Vec3{};
      }
      return;
    }
    const contact::PairTerms t = contact::pair_terms<kJkr>(
        c, laws.vdw, d, ri, rj, p.velocity[i] - p.velocity[j], ri * p.omega[i] + rj * p.omega[j],
        list.shear[k], list.touching[k] != 0);
    if (t.touching) {
      ++stats.contacts;
      stats.clamped += t.clamped;
      stats.sliding += t.sliding;
      stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, t.overlap / std::min(ri, rj));
    }
    stats.vdw_pairs += t.in_vdw;
    if constexpr (kRecord) {
      (*visit)({static_cast<std::uint32_t>(i), j, t.overlap, t.fn * t.n, t.ft, t.n * -t.f_vdw});
    } else {
      list.shear[k] = t.shear;
      list.touching[k] = t.touching ? 1 : 0;
      sums[i].force += t.force;
      sums[i].torque += ri * t.arm;
      sums[i].fn += t.load;
      sums[j].force -= t.force;
      sums[j].torque += rj * t.arm;
      sums[j].fn += t.load;
      if (relative_roll) {
        const Vec3 q = laws::relative_rolling_per_radius(m.rolling_friction, t.load, dt,
                                                         p.omega[i] - p.omega[j], ri, p.inertia[i],
                                                         rj, p.inertia[j]);
        sums[i].torque -= ri * q;
        sums[j].torque += rj * q;
      }
    }
  };

  // The floor's terms on sphere i, if it is near the floor (inside its vdW
  // range, or touching it now or last step; the closing pass's test).
  auto floor = [&](std::size_t i, Vec3& shear, std::uint8_t& touching, contact::FloorTerms& fl) {
    if (!domain.floor) return false;
    if (!(p.position[i].z - p.radius[i] < floor_reach) && touching == 0) return false;
    fl = contact::floor_interaction<kJkr>(floor_in, p.position[i], p.velocity[i], p.omega[i],
                                          p.radius[i], p.inertia[i], shear, touching);
    if (fl.touching) {
      ++stats.floor_contacts;
      stats.clamped += fl.clamped;
      stats.sliding += fl.sliding;
      stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, fl.overlap / p.radius[i]);
    }
    stats.vdw_pairs += fl.in_vdw_range;
    return true;
  };

  if constexpr (kRecord) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = list.row_begin(i); k < list.row_end(i); ++k) pair(i, k);
      Vec3 shear = list.floor_shear[i];
      std::uint8_t touching = list.floor_touching[i];
      contact::FloorTerms fl;
      if (floor(i, shear, touching, fl) && (fl.touching || norm2(fl.vdw_force) > 0.0)) {
        (*visit)({static_cast<std::uint32_t>(i), PairRecord::kFloor, fl.overlap, fl.normal_force,
                  fl.tangential_force, fl.vdw_force});
      }
    }
    return stats;
  }

  for (std::size_t i = n; i-- > 0;) {
    for (std::uint32_t k = list.row_end(i); k-- > list.row_begin(i);) pair(i, k);
  }
  const bool rolling_abs = laws.rolling && !relative_roll;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f{0.0, 0.0, -p.mass[i] * g};
    Vec3 t{};
    double fn = 0.0;
    if (contact::FloorTerms fl; floor(i, list.floor_shear[i], list.floor_touching[i], fl)) {
      f += fl.force;
      t = fl.torque;
      fn = fl.fn;
    }
    f += sums[i].force;
    t += sums[i].torque;
    fn += sums[i].fn;
    // Rolling friction acts on the total (docs/PHYSICS.md section 5).
    if (rolling_abs)
      t +=
          laws::rolling_torque(p.omega[i], m.rolling_friction * p.radius[i] * fn, p.inertia[i], dt);
    p.force[i] = f;
    p.torque[i] = t;
  }
  return stats;
}

}  // namespace finepack
