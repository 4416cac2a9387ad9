#include "engine/force_field.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "engine/contact_terms.hpp"
#include "laws/rolling.hpp"

namespace finepack {
namespace {

// The per-pair reference: one serial pass, in the stepping path's order
// (force_pipeline.cpp), so that the two give the same bits: the pairs in
// falling entry order, each pair's terms added to both particles' sums;
// then per particle gravity, the floor, the sums and rolling friction, in
// that order. The records of the outputs' evaluation go in rising order
// instead (rows, then each row's floor), the order of contacts.csv.
template <bool kJkr>
class ReferencePass {
 public:
  // recording: the outputs' pass, which writes no history; counted: per
  // row, whether its pairs count in the statistics (null: all).
  ReferencePass(const ForceSettings& s, double reach, Particles& p, const Domain& domain,
                VerletList& list, double history_dt, bool recording, const std::uint8_t* counted)
      : recording_(recording),
        counted_(counted),
        s_(s),
        p_(p),
        domain_(domain),
        list_(list),
        reach_(reach),
        relative_roll_(s.laws.rolling && s.laws.rolling_mode == RollingMode::kRelative),
        c_(contact_constants(s.material, s.laws, history_dt, reach)),
        floor_in_{c_, s.laws.vdw && s.laws.vdw_floor, relative_roll_, s.material.rolling_friction,
                  s.dt},
        floor_reach_(s.laws.vdw && s.laws.vdw_floor ? reach : 0.0) {}

  // Every interacting pair and floor contact to `visit`; no state changes.
  ForceStats record(const PairVisitor& visit) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      for (std::uint32_t k = list_.row_begin(i); k < list_.row_end(i); ++k) {
        // JKR's reach holds pairs that never touched: those interact with nothing.
        if (const auto t = pair(i, k); t && (!kJkr || t->touching)) {
          visit({static_cast<std::uint32_t>(i), list_.partner(k), t->overlap, t->fn * t->n, t->ft,
                 t->n * -t->f_vdw, t->touching, t->n * -t->adhesion});
        }
      }
      Vec3 shear = list_.floor_shear[i];
      std::uint8_t touching = list_.floor_touching[i];
      contact::FloorTerms fl;
      if (floor(i, shear, touching, fl) && (fl.touching || norm2(fl.vdw_force) > 0.0)) {
        visit({static_cast<std::uint32_t>(i), PairRecord::kFloor, fl.overlap, fl.normal_force,
               fl.tangential_force, fl.vdw_force, fl.touching, Vec3{0.0, 0.0, -fl.adhesion}});
      }
    }
    return stats_;
  }

  // Overwrites the particles' force and torque and advances the histories.
  ForceStats forces() {
    const std::size_t n = p_.size();
    sums_.assign(n, Sum{});
    for (std::size_t i = n; i-- > 0;) {
      for (std::uint32_t k = list_.row_end(i); k-- > list_.row_begin(i);) {
        if (const auto t = pair(i, k)) add_pair(i, k, *t);
      }
    }
    const double g = s_.laws.gravity ? s_.gravity : 0.0;
    const bool rolling_abs = s_.laws.rolling && !relative_roll_;
    const double mu_r = s_.material.rolling_friction;
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 f{0.0, 0.0, -p_.mass[i] * g};
      Vec3 t{};
      double fn = 0.0;
      if (contact::FloorTerms fl; floor(i, list_.floor_shear[i], list_.floor_touching[i], fl)) {
        f += fl.force;
        t = fl.torque;
        fn = fl.fn;
      }
      f += sums_[i].force;
      t += sums_[i].torque;
      fn += sums_[i].fn;
      // Rolling friction acts on the total (docs/PHYSICS.md section 5).
      if (rolling_abs)
        t += laws::rolling_torque(p_.omega[i], mu_r * p_.radius[i] * fn, p_.inertia[i], s_.dt);
      p_.force[i] = f;
      p_.torque[i] = t;
    }
    return stats_;
  }

 private:
  struct Sum {
    Vec3 force, torque;  // N, N m
    double fn = 0.0;     // sum of the normal loads, N
  };

  // Entry k of row i: its terms if the pair is in range, counted; out of
  // range its history is forgotten (in the forces' pass).
  std::optional<contact::PairTerms> pair(std::size_t i, std::uint32_t k) {
    const std::uint32_t j = list_.partner(k);
    const double ri = p_.radius[i], rj = p_.radius[j];
    const Vec3 d = domain_.minimum_image(p_.position[i] - p_.position[j]);
    const double cut = ri + rj + reach_;
    if (!(norm2(d) < cut * cut)) {
      forget(k);
      return std::nullopt;
    }
    // JKR holds the spheres' adhesion: no Hamaker term beside it (as the stepping path).
    const contact::PairTerms t = contact::pair_terms<kJkr>(
        c_, s_.laws.vdw && !kJkr, d, ri, rj, p_.velocity[i] - p_.velocity[j],
        ri * p_.omega[i] + rj * p_.omega[j], list_.shear[k], list_.touching[k] != 0);
    if (!counts(i)) return t;
    if (t.touching) {
      ++stats_.contacts;
      stats_.clamped += t.clamped;
      stats_.sliding += t.sliding;
      stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, t.overlap / std::min(ri, rj));
    }
    stats_.vdw_pairs += t.in_vdw;
    return t;
  }

  void forget(std::uint32_t k) {
    if (recording_) return;
    list_.touching[k] = 0;
    list_.shear[k] = Vec3{};
  }

  // The pair's new history, and its terms on both particles.
  void add_pair(std::size_t i, std::uint32_t k, const contact::PairTerms& t) {
    const std::uint32_t j = list_.partner(k);
    const double ri = p_.radius[i], rj = p_.radius[j];
    list_.shear[k] = t.shear;
    list_.touching[k] = t.touching ? 1 : 0;
    sums_[i].force += t.force;
    sums_[i].torque += ri * t.arm;
    sums_[i].fn += t.load;
    sums_[j].force -= t.force;
    sums_[j].torque += rj * t.arm;
    sums_[j].fn += t.load;
    if (relative_roll_) {
      const Vec3 q = laws::relative_rolling_per_radius(s_.material.rolling_friction, t.load, s_.dt,
                                                       p_.omega[i] - p_.omega[j], ri, p_.inertia[i],
                                                       rj, p_.inertia[j]);
      sums_[i].torque -= ri * q;
      sums_[j].torque += rj * q;
    }
  }

  // The floor's terms on sphere i, if it is near the floor (inside its vdW
  // range, or touching it now or last step; the closing pass's test).
  bool floor(std::size_t i, Vec3& shear, std::uint8_t& touching, contact::FloorTerms& fl) {
    if (!domain_.floor) return false;
    if (!(p_.position[i].z - p_.radius[i] < floor_reach_) && touching == 0) return false;
    fl = contact::floor_interaction<kJkr>(floor_in_, p_.position[i], p_.velocity[i], p_.omega[i],
                                          p_.radius[i], p_.inertia[i], shear, touching);
    if (!counts(i)) return true;
    if (fl.touching) {
      ++stats_.floor_contacts;
      stats_.clamped += fl.clamped;
      stats_.sliding += fl.sliding;
      stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, fl.overlap / p_.radius[i]);
    }
    stats_.vdw_pairs += fl.in_vdw_range;
    return true;
  }

  [[nodiscard]] bool counts(std::size_t row) const { return !counted_ || counted_[row] != 0; }

  const bool recording_;
  const std::uint8_t* const counted_;
  const ForceSettings& s_;
  Particles& p_;
  const Domain& domain_;
  VerletList& list_;
  const double reach_;
  const bool relative_roll_;
  const ContactConstants c_;
  const contact::FloorInput floor_in_;
  const double floor_reach_;
  std::vector<Sum> sums_;
  ForceStats stats_;
};

template <bool kJkr>
ForceStats reference(const ForceSettings& s, double reach, Particles& p, const Domain& domain,
                     VerletList& list, double history_dt, const PairVisitor* visit,
                     const std::uint8_t* counted) {
  ReferencePass<kJkr> pass(s, reach, p, domain, list, history_dt, visit != nullptr, counted);
  return visit ? pass.record(*visit) : pass.forces();
}

}  // namespace

double ForceField::reach() const {
  if (s_.laws.normal_law == NormalLaw::kJkr) return s_.material.jkr_reach;
  return s_.laws.vdw ? s_.material.vdw_cutoff : 0.0;
}

ForceStats ForceField::compute(Particles& particles, const Domain& domain, VerletList& list,
                               double history_dt, const PairVisitor* visit) {
  if (s_.laws.normal_law == NormalLaw::kJkr) {
    return reference<true>(s_, reach(), particles, domain, list, history_dt, visit, counted_);
  }
  return reference<false>(s_, reach(), particles, domain, list, history_dt, visit, counted_);
}

}  // namespace finepack
