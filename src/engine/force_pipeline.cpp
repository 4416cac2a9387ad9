// The stepping force evaluation, ForceField::compute_and_kick: the physics of
// the per-pair reference in force_field.cpp, arranged for speed.
//
//   1. Rows (particles) are cut into fixed blocks of kBlockRows. Blocks do not
//      depend on the thread count, so every sum has one order and results are
//      bit-identical for any number of threads.
//   2. Per block, the inputs of the list entries whose pair is in range
//      (touching or inside the vdW cut-off) are packed into contiguous arrays,
//      and a branch-free kernel (contact_kernel.hpp) computes each pair's
//      force, torque arm and new tangential history, vectorised. Results sit
//      at the pair's packed position; entries out of range point at a zero.
//   3. Per particle, a gather adds gravity and the floor, its own pairs, the
//      pairs where it is the partner (through the list's transposed index)
//      and rolling friction, then applies the closing half kick.
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "engine/contact_kernel.hpp"
#include "engine/contact_terms.hpp"
#include "engine/force_field.hpp"
#include "laws/rolling.hpp"

namespace finepack {
namespace {

constexpr std::size_t kBlockRows = 128;

std::size_t block_count(std::size_t n) { return (n + kBlockRows - 1) / kBlockRows; }

// Minimum image for positions inside the box (|d| < L) with two selects:
// equal, bit for bit, to Domain::minimum_image on such separations.
inline double nearest_image_select(double d, double l) {
  const double h = 0.5 * l;
  d = d > h ? d - l : d;
  d = d < -h ? d + l : d;
  return d;
}

}  // namespace

void ForceField::size_pipeline(std::size_t n, std::size_t pairs) {
  // Same sizes as last step: resize() is a no-op, nothing is allocated.
  pipe_.packed.resize(static_cast<std::size_t>(omp_get_max_threads()));
  pipe_.result.resize(pairs + 1);  // the last one stays zero: entries out of range
  pipe_.result[pairs] = {};
  pipe_.slot_of_entry.resize(pairs);
  normal_sum_.resize(n);
  if (s_.laws.rolling && s_.laws.rolling_mode == RollingMode::kRelative) {
    pipe_.roll_torque.resize(pairs + 1);
    pipe_.roll_torque[pairs] = {};
  }
}

ForceStats ForceField::compute_and_kick(Particles& particles, const Domain& domain,
                                        VerletList& list) {
  const bool relative = s_.laws.rolling && s_.laws.rolling_mode == RollingMode::kRelative;
  if (s_.laws.vdw) {
    return relative ? pipeline<true, true>(particles, domain, list)
                    : pipeline<true, false>(particles, domain, list);
  }
  return relative ? pipeline<false, true>(particles, domain, list)
                  : pipeline<false, false>(particles, domain, list);
}

template <bool kVdw, bool kRelativeRoll>
ForceStats ForceField::pipeline(Particles& p, const Domain& domain, VerletList& list) {
  const std::size_t n = p.size();
  size_pipeline(n, list.pair_count());
  const std::size_t blocks = block_count(n);

  const MaterialParams& m = s_.material;
  const LawSwitches& laws = s_.laws;
  const double dt = s_.dt;
  const double reach = this->reach();
  const double g = laws.gravity ? s_.gravity : 0.0;
  // Switched-off laws become zero factors, so the kernel has no branches.
  const KernelConstants kc_in{laws.normal ? m.contact_modulus() : 0.0,
                              laws.damping ? m.damping : 0.0,
                              m.slip_ratio(),
                              laws.tangential ? m.friction : 0.0,
                              laws.tangential,
                              dt,
                              reach,
                              m.min_separation,
                              m.hamaker / 6.0 * 64.0};
  const double mu_r = m.rolling_friction;
  const contact::FloorInput floor_in{m, laws, m.contact_modulus(), reach, dt, dt, kRelativeRoll};

  Pipeline::Result* const result = pipe_.result.data();
  std::uint32_t* const slot = pipe_.slot_of_entry.data();
  const std::uint32_t* const partner = list.partners();
  const std::uint32_t* const row_of = list.rows();
  const std::uint32_t zero_slot = static_cast<std::uint32_t>(list.pair_count());
  const double lx = domain.lx, ly = domain.ly;
  // Spheres lower than this interact with the floor.
  const double floor_reach = laws.vdw && laws.vdw_floor ? reach : 0.0;
  Vec3* const roll = kRelativeRoll ? pipe_.roll_torque.data() : nullptr;
  const Vec3* const x = p.position.data();
  const Vec3* const v = p.velocity.data();
  const Vec3* const w = p.omega.data();
  const double* const radius = p.radius.data();
  const double* const inertia = p.inertia.data();
  Vec3* const shear = list.shear.data();
  std::uint8_t* const touching = list.touching.data();

  ForceStats total;

  // Each thread takes a run of blocks with an equal share of the time they
  // took last step (measured: the bottom of a bed, with the floor and more
  // contacts, costs more than its share of entries); in the gather, whose
  // cost is even, an equal run. Runs keep each thread on mostly the same
  // particles step after step: moving blocks between threads (dynamic
  // scheduling) costs more in cache traffic than it saves. Which thread does
  // a block changes no result.
  std::vector<double>& cost = pipe_.block_seconds;
  if (cost.size() != blocks) cost.assign(blocks, 1.0);
  std::vector<double>& cost_before = pipe_.block_seconds_before;
  cost_before.resize(blocks + 1);
  cost_before[0] = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) cost_before[b + 1] = cost_before[b] + cost[b];
  const auto share_start = [&](int t, int threads) -> std::size_t {
    if (t >= threads) return blocks;  // the last run ends at the end, whatever the timings
    const double target = cost_before[blocks] * t / threads;
    return static_cast<std::size_t>(
        std::lower_bound(cost_before.begin(), cost_before.end() - 1, target) - cost_before.begin());
  };

#pragma omp parallel
  {
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    const std::size_t my_first = share_start(thread, threads);
    const std::size_t my_last = share_start(thread + 1, threads);
    // The gather costs the same per particle everywhere: equal runs of blocks.
    const std::size_t gather_first = blocks * static_cast<std::size_t>(thread) / threads;
    const std::size_t gather_last = blocks * static_cast<std::size_t>(thread + 1) / threads;
    std::size_t contacts = 0, floor_contacts = 0, vdw_pairs = 0, clamped = 0, sliding = 0;
    double max_overlap_ratio = 0.0;
    for (std::size_t b = my_first; b < my_last; ++b) {
      const double started = omp_get_wtime();
      const std::size_t first = b * kBlockRows;
      const std::size_t last = std::min(n, first + kBlockRows);
      // Find the pairs in range: every entry is written, the position
      // advances only for those in range (no branch); entries out of range
      // point at the zero result. Then pack the pairs in range into
      // contiguous arrays for the kernel.
      const std::uint32_t base = list.row_begin(first);
      PackedPairs& pk = pipe_.packed[static_cast<std::size_t>(omp_get_thread_num())];
      pk.reserve_for(list.row_begin(last) - base + 1);
      std::uint32_t pairs = 0;
      const std::uint32_t entries_end = list.row_begin(last);
      {
        // Raw pointers: the byte store to `touching` may alias anything, and
        // would otherwise make the compiler reload every vector's data pointer.
        std::uint32_t* const entry_out = pk.entry.data();
        std::uint32_t* const owner_out = pk.owner.data();
        double* const dx_out = pk.dx.data();
        double* const dy_out = pk.dy.data();
        double* const dz_out = pk.dz.data();
        for (std::uint32_t k = base; k < entries_end; ++k) {  // one loop: no row ends to mispredict
          const std::uint32_t i = row_of[k], j = partner[k];
          const double dx = nearest_image_select(x[i].x - x[j].x, lx);
          const double dy = nearest_image_select(x[i].y - x[j].y, ly);
          const double dz = x[i].z - x[j].z;
          const double cut = radius[i] + radius[j] + reach;
          const bool in_range = dx * dx + dy * dy + dz * dz < cut * cut;
          entry_out[pairs] = k;
          owner_out[pairs] = i;
          dx_out[pairs] = dx, dy_out[pairs] = dy, dz_out[pairs] = dz;
          // Arithmetic, not ?:, so the compiler cannot make it a branch
          // (which mispredicts on the ~half of a bed's entries out of range).
          const std::uint32_t in = static_cast<std::uint32_t>(in_range);
          slot[k] = zero_slot - in * (zero_slot - (base + pairs));
          if (touching[k] > in) {  // touched last step, out of range now: forget the history
            touching[k] = 0;
            shear[k] = Vec3{};
          }
          pairs += in;
        }
      }
      {
        const std::uint32_t* const entry_in = pk.entry.data();
        const std::uint32_t* const owner_in = pk.owner.data();
        double* const ri_out = pk.ri.data();
        double* const rj_out = pk.rj.data();
        double* const dvx = pk.dvx.data();
        double* const dvy = pk.dvy.data();
        double* const dvz = pk.dvz.data();
        double* const cwx = pk.cwx.data();
        double* const cwy = pk.cwy.data();
        double* const cwz = pk.cwz.data();
        double* const sx = pk.sx.data();
        double* const sy = pk.sy.data();
        double* const sz = pk.sz.data();
        for (std::uint32_t a = 0; a < pairs; ++a) {
          const std::uint32_t k = entry_in[a], i = owner_in[a], j = partner[k];
          const double ri = radius[i], rj = radius[j];
          ri_out[a] = ri, rj_out[a] = rj;
          dvx[a] = v[i].x - v[j].x, dvy[a] = v[i].y - v[j].y, dvz[a] = v[i].z - v[j].z;
          cwx[a] = ri * w[i].x + rj * w[j].x;
          cwy[a] = ri * w[i].y + rj * w[j].y;
          cwz[a] = ri * w[i].z + rj * w[j].z;
          sx[a] = shear[k].x, sy[a] = shear[k].y, sz[a] = shear[k].z;
        }
      }
      KernelCounts kc;
      if (contact_kernel<kVdw, false>(pk, pairs, kc_in, kc) > 0) {
        contact_kernel<kVdw, true>(pk, pairs, kc_in, kc);
      }
      contacts += kc.contacts;
      vdw_pairs += kc.vdw_pairs;
      clamped += kc.clamped;
      sliding += kc.sliding;
      max_overlap_ratio = std::max(max_overlap_ratio, kc.max_overlap_ratio);
      for (std::uint32_t a = 0; a < pairs; ++a) {
        const std::uint32_t k = pk.entry[a];
        shear[k] = {pk.ex[a], pk.ey[a], pk.ez[a]};
        touching[k] = pk.touching[a];
        result[base + a] = {{pk.fx[a], pk.fy[a], pk.fz[a]}, {pk.ax[a], pk.ay[a], pk.az[a]}, pk.fn[a]};
        if constexpr (kRelativeRoll) {
          const std::uint32_t i = pk.owner[a], j = list.partner(k);
          Vec3 on_i{}, on_j{};
          contact::relative_rolling(m, pk.fn[a], dt, w[i] - w[j], radius[i], inertia[i],
                                    radius[j], inertia[j], on_i, on_j);
          // on_i = -R_i q and on_j = +R_j q for one vector q: store q.
          roll[base + a] = on_j / radius[j];
        }
      }

      // Gravity and the floor, one sphere at a time; the floor call only for
      // spheres that touch it, touched it last step or are in its vdW range.
      for (std::size_t i = first; i < last; ++i) {
        Vec3 f{0.0, 0.0, -p.mass[i] * g};
        Vec3 t{};
        double fn = 0.0;
        if (domain.floor && (x[i].z - radius[i] < floor_reach || list.floor_touching[i])) {
          const contact::FloorTerms fl = contact::floor_interaction(
              floor_in, x[i], v[i], w[i], radius[i], inertia[i], list.floor_shear[i],
              list.floor_touching[i]);
          f += fl.force;
          t = fl.torque;
          fn = fl.fn;
          if (fl.touching) {
            ++floor_contacts;
            clamped += fl.clamped;
            sliding += fl.sliding;
            max_overlap_ratio = std::max(max_overlap_ratio, fl.overlap / radius[i]);
          }
          if (fl.in_vdw_range) ++vdw_pairs;
        }
        p.force[i] = f;
        p.torque[i] = t;
        normal_sum_[i] = fn;
      }
      cost[b] = 0.5 * cost[b] + 0.5 * (omp_get_wtime() - started);  // smoothed
    }

    // Integer sums and a max: the same whatever the order.
#pragma omp critical(finepack_force_stats)
    {
      total.contacts += contacts;
      total.floor_contacts += floor_contacts;
      total.vdw_pairs += vdw_pairs;
      total.clamped += clamped;
      total.sliding += sliding;
      total.max_overlap_ratio = std::max(total.max_overlap_ratio, max_overlap_ratio);
    }
#pragma omp barrier

    // Gather, rolling friction (MODEL.md section 5) and the closing half kick.
    const double half_dt = 0.5 * dt;
    for (std::size_t b = gather_first; b < gather_last; ++b) {
      const std::size_t first = b * kBlockRows;
      const std::size_t last = std::min(n, first + kBlockRows);
      for (std::size_t j = first; j < last; ++j) {
        Vec3 f = p.force[j];
        Vec3 t = p.torque[j];
        double fn = normal_sum_[j];
        const double r_own = radius[j];
        for (std::uint32_t k = list.row_begin(j); k < list.row_end(j); ++k) {
          const std::uint32_t q = slot[k];
          f += result[q].force;
          t += r_own * result[q].arm;
          fn += result[q].fn;
          if constexpr (kRelativeRoll) t -= r_own * roll[q];
        }
        for (std::uint32_t c = list.col_begin(j); c < list.col_end(j); ++c) {
          const std::uint32_t q = slot[list.col_entry(c)];
          f -= result[q].force;
          t += r_own * result[q].arm;
          fn += result[q].fn;
          if constexpr (kRelativeRoll) t += r_own * roll[q];
        }
        if (laws.rolling && !kRelativeRoll) {
          t += laws::rolling_torque(p.omega[j], mu_r * r_own * fn, p.inertia[j], dt);
        }
        p.force[j] = f;
        p.torque[j] = t;
        p.velocity[j] += f * (half_dt / p.mass[j]);
        p.omega[j] += t * (half_dt / p.inertia[j]);
      }
    }
  }

  return total;
}

}  // namespace finepack
