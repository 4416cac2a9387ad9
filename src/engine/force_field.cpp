#include "engine/force_field.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "engine/mesh_terms.hpp"
#include "laws/rolling.hpp"
#include "model/constants_table.hpp"
#include "model/pair_evaluator.hpp"

namespace finepack {
namespace {

// The per-pair reference: one serial pass, in the stepping path's order
// (force_pipeline.cpp), so that the two give the same bits: the pairs in
// falling entry order, each pair's terms added to both particles' sums;
// then per particle gravity, the floor, the sums and rolling friction, in
// that order. The records of the outputs' evaluation go in rising order
// instead (rows, then each row's floor), the order of contacts.csv.
// kMixed: the pairs' constants differ by their pairs of materials (as the
// stepping path's: force_pipeline.cpp).
template <class Model, bool kMixed>
class ReferencePass {
  using Eval = model::PairEvaluator<Model>;
  using Constants = typename Model::Constants;

 public:
  // recording: the outputs' pass, which writes no history; counted: per
  // row, whether its pairs count in the statistics (null: all).
  ReferencePass(const ForceSettings& s, Particles& p, const Domain& domain, VerletList& list,
                double history_dt, bool recording, const std::uint8_t* counted, double time)
      : recording_(recording),
        counted_(counted),
        s_(s),
        p_(p),
        domain_(domain),
        list_(list),
        reach_(s.reaches.reach()),
        table_(s.materials, s.laws, s.reaches, history_dt),
        walls_attract_(Model::Cohesion::kActsAtDistance && s.laws.vdw_floor),
        reach_of_walls_(walls_attract_ ? s.reaches.cutoff : 0.0),
        reach_of_meshes_(std::max(reach_of_walls_, s.reaches.normal)),
        time_(time) {
    place_walls(s.walls, time, placed_);
  }

  // Every interacting pair and floor contact to `visit`; no state changes.
  ForceStats record(const PairVisitor& visit, bool walls_only) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      for (std::uint32_t k = list_.row_begin(i); !walls_only && k < list_.row_end(i); ++k) {
        // A reach beyond touching (JKR's) holds pairs that never touched:
        // those interact with nothing.
        if (const auto t = pair(i, k); t && (!Model::Normal::kHoldsPastTouching || t->contact)) {
          visit({static_cast<std::uint32_t>(i), list_.partner(k), t->overlap,
                 t->normal_force * t->n, t->tangential, t->n * -t->attraction, t->contact,
                 t->n * -t->adhesion, t->n});
        }
      }
      // On copies of the sphere's wall histories: nothing changes.
      const std::size_t slots = list_.wall_slots();
      Vec3 shear[kMaxWallSlots];
      std::uint8_t contact[kMaxWallSlots];
      std::copy_n(&list_.wall_shear[list_.wall_slot(i, 0)], slots, shear);
      std::copy_n(&list_.wall_contact[list_.wall_slot(i, 0)], slots, contact);
      walls(i, shear, contact, [&](std::size_t w, const model::WallTerms& fl, const Vec3& normal) {
        if (fl.contact || norm2(fl.attraction_force) > 0.0) {
          visit({static_cast<std::uint32_t>(i), PairRecord::wall(w), fl.overlap, fl.normal_force,
                 fl.tangential_force, fl.attraction_force, fl.contact, normal * -fl.adhesion,
                 normal});
        }
      });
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
    const bool rolling_abs = s_.laws.rolling && !Model::Rolling::kPerContact;
    // Several materials: the loads come weighted by their pairs' mu_r.
    const double mu_r = kMixed ? 1.0 : table_.pairs[table_.first].rolling.mu_r;
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 f{0.0, 0.0, -p_.mass[i] * g};
      // The walls' terms, the floor first, summed before they join
      // gravity (the stepping path's order).
      Vec3 wall_f, t;
      double load = 0.0;
      bool on_wall = false;
      walls(i, &list_.wall_shear[list_.wall_slot(i, 0)], &list_.wall_contact[list_.wall_slot(i, 0)],
            [&](std::size_t, const model::WallTerms& fl, const Vec3&) {
              if (on_wall) {
                wall_f += fl.force, t += fl.torque, load += fl.load;
              } else {
                wall_f = fl.force, t = fl.torque, load = fl.load;
              }
              on_wall = true;
            });
      // The external load after the walls (the stepping path's order).
      if (p_.has_external()) {
        if (on_wall) {
          wall_f += p_.external_force[i], t += p_.external_torque[i];
        } else {
          wall_f = p_.external_force[i], t = p_.external_torque[i];
        }
        on_wall = true;
      }
      if (on_wall) f += wall_f;
      f += sums_[i].force;
      t += sums_[i].torque;
      load += sums_[i].load;
      // Rolling friction acts on the total (docs/PHYSICS.md section 5).
      if (rolling_abs)
        t += laws::rolling_torque(p_.omega[i], mu_r * p_.radius[i] * load, p_.inertia[i], s_.dt);
      p_.force[i] = f;
      p_.torque[i] = t;
    }
    return stats_;
  }

 private:
  struct Sum {
    Vec3 force, torque;  // N, N m
    double load = 0.0;   // sum of the normal loads, N
  };

  // Entry k of row i: its terms if the pair is in range, counted; out of
  // range its history is forgotten (in the forces' pass).
  std::optional<model::PairTerms> pair(std::size_t i, std::uint32_t k) {
    const std::uint32_t j = list_.partner(k);
    const double ri = p_.radius[i], rj = p_.radius[j];
    const Vec3 d = domain_.minimum_image(p_.position[i] - p_.position[j]);
    const double cut = ri + rj + reach_;
    if (!(norm2(d) < cut * cut)) {
      forget(k);
      return std::nullopt;
    }
    const model::PairTerms t =
        Eval::pair(constants(i, j), d, ri, rj, p_.velocity[i] - p_.velocity[j],
                   ri * p_.omega[i] + rj * p_.omega[j], list_.shear[k], list_.contact[k] != 0);
    if (!counts(i)) return t;
    if (t.contact) {
      ++stats_.contacts;
      stats_.clamped += t.clamped;
      stats_.sliding += t.sliding;
      stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, t.overlap / std::min(ri, rj));
    }
    stats_.vdw_pairs += t.attracts;
    return t;
  }

  void forget(std::uint32_t k) {
    if (recording_) return;
    list_.contact[k] = 0;
    list_.shear[k] = Vec3{};
  }

  // The pair's new history, and its terms on both particles.
  void add_pair(std::size_t i, std::uint32_t k, const model::PairTerms& t) {
    const std::uint32_t j = list_.partner(k);
    const double ri = p_.radius[i], rj = p_.radius[j];
    const double mu_r = constants(i, j).rolling.mu_r;
    list_.shear[k] = t.shear;
    list_.contact[k] = t.contact ? 1 : 0;
    const double load = kMixed && !Model::Rolling::kPerContact ? t.load * mu_r : t.load;
    sums_[i].force += t.force;
    sums_[i].torque += ri * t.arm;
    sums_[i].load += load;
    sums_[j].force -= t.force;
    sums_[j].torque += rj * t.arm;
    sums_[j].load += load;
    if constexpr (Model::Rolling::kPerContact) {
      const Vec3 q = laws::relative_rolling_per_radius(
          mu_r, t.load, s_.dt, p_.omega[i] - p_.omega[j], ri, p_.inertia[i], rj, p_.inertia[j]);
      sums_[i].torque -= ri * q;
      sums_[j].torque += rj * q;
    }
  }

  // The walls' terms on sphere i, the floor first, each where the sphere
  // is near the wall (inside its attraction's range, or in contact now or
  // last step; the closing pass's test): add(w, terms, the wall's normal
  // at the sphere) per wall w, and per contact of a mesh. `shear`,
  // `contact`: the sphere's row of wall history slots, advanced.
  template <class Add>
  void walls(std::size_t i, Vec3* shear, std::uint8_t* contact, Add&& add) {
    const Vec3 &x = p_.position[i], &v = p_.velocity[i], &omega = p_.omega[i];
    const double r = p_.radius[i];
    for (std::size_t w = 0; w < 1 + placed_.size(); ++w) {
      const Constants& c = table_.wall(w, p_.material[i]);
      const auto take = [&](model::WallTerms fl, const Vec3& normal) {
        if (kMixed && !Model::Rolling::kPerContact) fl.load *= c.rolling.mu_r;
        count(i, w, fl);
        add(w, fl, normal);
      };
      if (w > 0 && placed_[w - 1].mesh) {
        WallPoint at[kMeshContacts];
        const std::size_t n = mesh_contacts_of(placed_[w - 1], x, r, reach_of_meshes_, at);
        mesh_terms<Model>(placed_[w - 1], w, c, at, n, v, omega, r, p_.inertia[i], s_.dt,
                          walls_attract_, shear, contact, take);
        continue;
      }
      WallPoint at{kUp, x.z, Vec3{}};
      if (w == 0) {
        if (!domain_.floor) continue;
      } else {
        at = nearest_point(placed_[w - 1], x);
      }
      const double gap = at.distance - r;
      if (!(gap < reach_of_walls_) && contact[w] == 0) continue;
      take(Eval::wall(c, at.normal, gap, v, at.velocity, omega, r, p_.inertia[i], s_.dt, shear[w],
                      contact[w], walls_attract_),
           at.normal);
    }
  }

  // A wall contact of sphere i with wall w into the statistics.
  void count(std::size_t i, std::size_t w, const model::WallTerms& fl) {
    if (!counts(i)) return;
    if (fl.contact) {
      ++(w > 0 ? stats_.wall_contacts : stats_.floor_contacts);
      stats_.clamped += fl.clamped;
      stats_.sliding += fl.sliding;
      stats_.max_overlap_ratio = std::max(stats_.max_overlap_ratio, fl.overlap / p_.radius[i]);
    }
    stats_.vdw_pairs += fl.attracts;
  }

  [[nodiscard]] bool counts(std::size_t row) const { return !counted_ || counted_[row] != 0; }

  // The constants of the pair of slots i and j.
  [[nodiscard]] const Constants& constants(std::size_t i, std::size_t j) const {
    if constexpr (kMixed) {
      return table_.pair(p_.material[i], p_.material[j]);
    } else {
      return table_.pairs[table_.first];
    }
  }

  static constexpr Vec3 kUp{0.0, 0.0, 1.0};  // the floor's normal
  const bool recording_;
  const std::uint8_t* const counted_;
  const ForceSettings& s_;
  Particles& p_;
  const Domain& domain_;
  VerletList& list_;
  const double reach_;
  const model::ConstantsTable<Model> table_;
  const bool walls_attract_;
  const double reach_of_walls_;
  const double reach_of_meshes_;  // a mesh's contacts are looked for this far past touching
  const double time_;             // s, where the moving walls are
  std::vector<PlacedWall> placed_;
  std::vector<Sum> sums_;
  ForceStats stats_;
};

}  // namespace

ForceStats ForceField::compute(Particles& particles, const Domain& domain, VerletList& list,
                               double history_dt, const PairVisitor* visit, bool walls_only) {
  const bool mixed = model::several_constants(s_.materials, s_.laws);
  return model::with_model(s_.laws, [&]<class Model>() {
    const auto evaluate = [&]<bool kMixed>() {
      ReferencePass<Model, kMixed> pass(s_, particles, domain, list, history_dt, visit != nullptr,
                                        counted_, time_);
      return visit ? pass.record(*visit, walls_only) : pass.forces();
    };
    return mixed ? evaluate.template operator()<true>() : evaluate.template operator()<false>();
  });
}

}  // namespace finepack
