// The branch-free sphere-sphere kernel of the stepping path: the contact
// model's pair evaluator (model/pair_evaluator.hpp: its normal, cohesion
// and tangential parts; docs/PHYSICS.md sections 2-4) for a packed block of
// pairs in range, one pair per SIMD lane.
//
// Everything a pair needs is copied first into contiguous arrays
// (PackedPairs), so every load is unit-stride and the loops vectorise
// without gathers; the evaluator's stages are branch-free inline functions
// over lanes, so each loop vectorises through them. The per-pair reference,
// ForceField::compute, runs the same stages one pair at a time: each pair's
// terms are the same bits on both paths (tests/test_force_pipeline.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "engine/pair_terms.hpp"
#include "model/pair_evaluator.hpp"

namespace finepack {

// Inputs and outputs of one block of pairs, structure of arrays.
// Pairs are padded to a multiple of this (a whole number of SIMD vectors,
// up to 8 doubles).
inline constexpr std::size_t kKernelPad = 8;

// The buffer of a block's pair arrays: `arrays` (each `capacity` doubles),
// then the terms records (kTermDoubles per pair), end to end in `storage`
// from its first cache line (each record fills one), zeroed. `capacity` is
// block_capacity(pairs): each array 96 B longer than a whole number of 4 kB
// pages, so that at the same pair the arrays fall 96 B apart modulo 4 kB.
// Arrays a multiple of 4 kB apart make the core take a load of one for a
// load of another's pending store (4K aliasing) and wait, which slows the
// kernel by half at block sizes of whole pages.
inline std::size_t block_capacity(std::size_t pairs) {
  return (pairs + 499) / 512 * 512 + 12;  // the least 512 m + 12 >= pairs
}
inline void lay_out_block_arrays(std::vector<double>& storage,
                                 std::span<std::span<double>* const> arrays,
                                 std::span<double>& terms, std::size_t capacity) {
  storage.assign((arrays.size() + kTermDoubles) * capacity + 7, 0.0);
  double* const start =
      storage.data() + (64 - reinterpret_cast<std::uintptr_t>(storage.data()) % 64) % 64 / 8;
  for (std::size_t k = 0; k < arrays.size(); ++k) *arrays[k] = {start + k * capacity, capacity};
  terms = {start + arrays.size() * capacity, kTermDoubles * capacity};
}

struct PackedPairs {
  // Views of one buffer (reserve_for), each `capacity` doubles long.
  // In: separation x_i - x_j (minimum image), radii, v_i - v_j,
  // R_i w_i + R_j w_j, and the stored tangential displacement.
  std::span<double> dx, dy, dz, ri, rj, dvx, dvy, dvz, cwx, cwy, cwz, shear_x, shear_y, shear_z;
  // Out: force on i, torque arm (torque on i is R_i arm, on j R_j arm), |Fn|,
  // new tangential displacement, touching flag.
  std::span<double> fx, fy, fz, ax, ay, az, fn, new_shear_x, new_shear_y, new_shear_z;
  // Passed between the kernel's loops: the unit normal, shear_max, the normal
  // force with vdW, r, the merged reciprocal, R_eff, 1 - |xi| / shear_max,
  // 1 / |xi| after the cap and the cap's factor on the displacement (applied
  // in the last loop: written back over its input in the cap's loop, GCC
  // makes the scaled displacement a masked store behind a branch on whether
  // any lane was capped, which mispredicts in vectors with pairs out of
  // contact).
  std::span<double> nx, ny, nz, shear_max, f_normal, r, inv_old2, r_eff, slack, inv_len, cap_scale;
  // After the kernel, per pair kTermDoubles: its outputs as pair_terms()
  // records (pair_terms.hpp), for the sums.
  std::span<double> terms;
  // 1 for touching, else 0; 8 bytes wide like the doubles, so the loop
  // vectorises 4 pairs at a time (a byte output makes GCC take 32 pairs per
  // iteration, spilling most of its registers to the stack).
  std::span<std::uint64_t> contact;
  // The list entry each packed pair came from (its row and partner are the
  // list's: not packed, one output stream fewer for find_and_pack, whose
  // output pointers already outnumber the registers).
  std::span<std::uint32_t> entry;
  // In a share of a decomposed run, 1 for a pair whose row this process
  // owns, else 0 (kernels with kCounted): a pair across two processes'
  // columns is on both, and counted by one (parallel/partition.hpp).
  std::span<std::uint64_t> counted;
  // With a normal part that holds contacts past touching: whether the pair
  // was in contact last step, copied from the list's flags by entry before
  // the kernel (a gather of bytes in the kernel's first loop would keep it
  // from vectorising).
  std::span<std::uint64_t> was_contact;
  // In a run of several materials: per pair, its pair of materials (the
  // index of its constants in the step's table), and the pair's rolling
  // friction for the sums.
  std::span<std::uint32_t> type;
  std::span<double> mu_r;

  PackedPairs() = default;
  PackedPairs(PackedPairs&&) = default;  // the views stay on the moved buffer
  PackedPairs& operator=(PackedPairs&&) = default;
  PackedPairs(const PackedPairs&) = delete;
  PackedPairs& operator=(const PackedPairs&) = delete;

  void reserve_for(std::size_t pairs) {
    if (capacity_ >= pairs) return;
    capacity_ = block_capacity(pairs);
    std::span<double>* const arrays[] = {
        &dx,       &dy,      &dz,    &ri,          &rj,          &dvx,
        &dvy,      &dvz,     &cwx,   &cwy,         &cwz,         &shear_x,
        &shear_y,  &shear_z, &fx,    &fy,          &fz,          &ax,
        &ay,       &az,      &fn,    &new_shear_x, &new_shear_y, &new_shear_z,
        &nx,       &ny,      &nz,    &shear_max,   &f_normal,    &r,
        &inv_old2, &r_eff,   &slack, &inv_len,     &cap_scale,   &mu_r};
    lay_out_block_arrays(storage_, arrays, terms, capacity_);
    contact_storage_.assign(capacity_, 0);
    contact = contact_storage_;
    counted_storage_.assign(capacity_, 0);
    counted = counted_storage_;
    was_contact_storage_.assign(capacity_, 0);
    was_contact = was_contact_storage_;
    entry_storage_.assign(capacity_, 0);
    entry = entry_storage_;
    if (!type.empty()) reserve_types();
  }

  // Room for the pairs' pairs of materials and rolling friction (runs of
  // several materials only: a run of one allocates and writes none).
  void reserve_types() {
    if (type.size() == capacity_) return;
    type_storage_.assign(capacity_, 0);
    type = type_storage_;
    mu_r_storage_.assign(capacity_, 0.0);
    mu_r = mu_r_storage_;
  }

  // Fills the slots from `pairs` up to the next multiple of kKernelPad with
  // unit spheres 10 m apart: finite through the kernel, not touching, not in
  // any vdW or JKR range, so they add nothing to the counts. Returns the padded
  // count; the caller reads back only the first `pairs` results.
  std::size_t pad(std::size_t pairs) {
    const std::size_t padded = (pairs + kKernelPad - 1) / kKernelPad * kKernelPad;
    for (std::size_t a = pairs; a < padded; ++a) {
      dx[a] = 10.0, dy[a] = 0.0, dz[a] = 0.0;
      ri[a] = rj[a] = 1.0;
      dvx[a] = dvy[a] = dvz[a] = cwx[a] = cwy[a] = cwz[a] = shear_x[a] = shear_y[a] = shear_z[a] =
          0.0;
      // An entry of this block (the first pair's; 0 when none): the kernel
      // reads last step's contact flag of the entry, and another thread may
      // be writing the flags of entries outside this block.
      entry[a] = pairs > 0 ? entry[0] : 0;
      counted[a] = 0;
      if (!type.empty()) type[a] = 0;
    }
    return padded;
  }

 private:
  std::size_t capacity_ = 0;
  std::vector<double> storage_;
  std::vector<std::uint64_t> contact_storage_, counted_storage_, was_contact_storage_;
  std::vector<std::uint32_t> entry_storage_, type_storage_;
  std::vector<double> mu_r_storage_;  // beside the block's arrays: only runs of several materials
};

struct KernelCounts {
  std::size_t contacts = 0, vdw_pairs = 0, clamped = 0, sliding = 0;
  double max_overlap_ratio = 0.0;
};

// The constants the kernel's stages read for pair q: one set for every
// pair (one material), or per pair, by the pair of materials its two
// spheres are made of (a table built once per step from the run's pairs of
// materials; `type` is packed beside the pairs).
template <class Model>
struct UniformConstants {
  typename Model::Constants c;
  [[nodiscard]] const typename Model::Constants& at(std::size_t /*q*/) const { return c; }
};
template <class Model>
struct ConstantsByPairType {
  const typename Model::Constants* table;
  const std::uint32_t* type;
  [[nodiscard]] const typename Model::Constants& at(std::size_t q) const { return table[type[q]]; }
};

// The kernel runs four loops over the block, one per stage of the pair
// evaluator, each short enough for the core to overlap the long chains
// (square root, division, square root ...) of several iterations: as one
// loop of some 250 instructions per 4 pairs, one iteration fills the
// reorder window and the chains of successive pairs run one after another.
// What passes from one stage to the next is stored as doubles in
// PackedPairs' arrays, so the arithmetic, in the same order, gives the same
// results bit for bit as one pair at a time (PairEvaluator::pair).
namespace kernel {

// Stage 1, the frame: the normal, the separation, R*, the reciprocals, and
// whether each pair is in contact (with a normal part that holds contacts
// past touching, b.was_contact holds last step's flags).
template <class Model, bool kCounted, class Consts>
inline void frame(PackedPairs& b, std::size_t count, const Consts& consts,
                  std::size_t& contacts_out, double& max_ratio_out) {
  using Eval = model::PairEvaluator<Model>;
  constexpr bool kHistory = Model::Normal::kHoldsPastTouching;
  const double* __restrict dx = b.dx.data();
  const double* __restrict dy = b.dy.data();
  const double* __restrict dz = b.dz.data();
  const double* __restrict rad_i = b.ri.data();
  const double* __restrict rad_j = b.rj.data();
  const double* __restrict shear_x_of = b.shear_x.data();
  const double* __restrict shear_y_of = b.shear_y.data();
  const double* __restrict shear_z_of = b.shear_z.data();
  const std::uint64_t* __restrict was_contact_of = b.was_contact.data();
  std::uint64_t* __restrict contact_out = b.contact.data();
  const std::uint64_t* __restrict counted_of = b.counted.data();
  double* __restrict n_x = b.nx.data();
  double* __restrict n_y = b.ny.data();
  double* __restrict n_z = b.nz.data();
  double* __restrict r_of = b.r.data();
  double* __restrict inv_old2_of = b.inv_old2.data();
  double* __restrict r_eff_of = b.r_eff.data();
  std::size_t contacts = 0;
  double max_ratio = 0.0;
#pragma omp simd reduction(+ : contacts) reduction(max : max_ratio)
  for (std::size_t q = 0; q < count; ++q) {
    const double ri = rad_i[q], rj = rad_j[q];
    const double shear_x = shear_x_of[q], shear_y = shear_y_of[q], shear_z = shear_z_of[q];
    const bool was_contact = kHistory && was_contact_of[q] != 0;
    const model::Frame<double> f =
        Eval::frame(consts.at(q), Vec3{dx[q], dy[q], dz[q]}, ri, rj,
                    shear_x * shear_x + shear_y * shear_y + shear_z * shear_z, was_contact);
    n_x[q] = f.n.x, n_y[q] = f.n.y, n_z[q] = f.n.z;
    const double ov = laws::touching(f.overlap) ? f.overlap : 0.0;
    r_eff_of[q] = f.r_eff;
    r_of[q] = f.r;
    inv_old2_of[q] = f.inv_old2;
    contact_out[q] = f.contact ? 1 : 0;
    contacts += (f.contact ? 1 : 0) & (kCounted ? counted_of[q] : 1);
    const double ratio = ov / (ri < rj ? ri : rj);  // std::min would take addresses
    max_ratio = max_ratio > ratio ? max_ratio : ratio;
  }
  contacts_out = contacts;
  max_ratio_out = max_ratio;
}

// Stage 2: the normal part (and the cohesion part's attraction), and
// Mindlin's stages 1 and 2 (laws/mindlin.hpp): the shear turned into the
// tangent plane and advanced. The series-only pass (kExactTilt false)
// counts, in `steep`, the contacts that need the exact form. With kCounted,
// only the pairs marked in b.counted count.
template <class Model, bool kExactTilt, bool kCounted, class Consts>
inline void normal_and_turn(PackedPairs& b, std::size_t count, const Consts& consts,
                            std::size_t& attracting_out, std::size_t& clamped_out,
                            std::size_t& steep_out) {
  using Eval = model::PairEvaluator<Model>;
  constexpr bool kHistory = Model::Normal::kHoldsPastTouching;
  const std::uint64_t* __restrict counted_of = b.counted.data();
  const double* __restrict rad_i = b.ri.data();
  const double* __restrict rad_j = b.rj.data();
  const double* __restrict dvx = b.dvx.data();
  const double* __restrict dvy = b.dvy.data();
  const double* __restrict dvz = b.dvz.data();
  const double* __restrict cwx = b.cwx.data();
  const double* __restrict cwy = b.cwy.data();
  const double* __restrict cwz = b.cwz.data();
  const double* __restrict shear_x_of = b.shear_x.data();
  const double* __restrict shear_y_of = b.shear_y.data();
  const double* __restrict shear_z_of = b.shear_z.data();
  const std::uint64_t* __restrict contact_of = b.contact.data();
  const double* __restrict n_x = b.nx.data();
  const double* __restrict n_y = b.ny.data();
  const double* __restrict n_z = b.nz.data();
  const double* __restrict r_of = b.r.data();
  const double* __restrict inv_old2_of = b.inv_old2.data();
  const double* __restrict r_eff_of = b.r_eff.data();
  double* __restrict fn_out = b.fn.data();
  double* __restrict new_shear_x_of = b.new_shear_x.data();
  double* __restrict new_shear_y_of = b.new_shear_y.data();
  double* __restrict new_shear_z_of = b.new_shear_z.data();
  double* __restrict shear_max_of = b.shear_max.data();
  double* __restrict f_normal_of = b.f_normal.data();
  std::size_t attracting = 0, clamped = 0, steep = 0;
#pragma omp simd reduction(+ : attracting, clamped, steep)
  for (std::size_t q = 0; q < count; ++q) {
    const double ri = rad_i[q], rj = rad_j[q];
    const double shear_x = shear_x_of[q], shear_y = shear_y_of[q], shear_z = shear_z_of[q];
    // The frame as stage 1 left it (a temporary: a named local whose
    // address the call takes would become a per-lane array in memory, and
    // the loop would not vectorise).
    const double r = r_of[q];
    const model::Loads<double> loads = Eval::template normal_and_turn<kExactTilt>(
        consts.at(q),
        model::Frame<double>{{n_x[q], n_y[q], n_z[q]},
                             r,
                             (ri + rj) - r,
                             r_eff_of[q],
                             inv_old2_of[q],
                             kHistory ? contact_of[q] != 0 : laws::touching((ri + rj) - r)},
        ri, rj, Vec3{dvx[q], dvy[q], dvz[q]}, Vec3{cwx[q], cwy[q], cwz[q]},
        Vec3{shear_x, shear_y, shear_z}, shear_x * shear_x + shear_y * shear_y + shear_z * shear_z);
    new_shear_x_of[q] = loads.shear.x;
    new_shear_y_of[q] = loads.shear.y;
    new_shear_z_of[q] = loads.shear.z;
    shear_max_of[q] = loads.shear_max;
    fn_out[q] = loads.load;
    f_normal_of[q] = loads.net_normal;
    if constexpr (!kExactTilt) steep += loads.steep ? 1 : 0;
    if constexpr (Model::Cohesion::kActsAtDistance)
      attracting += (loads.attracts ? 1 : 0) & (kCounted ? counted_of[q] : 1);
    clamped += (loads.clamped ? 1 : 0) & (kCounted ? counted_of[q] : 1);
  }
  attracting_out = attracting;
  clamped_out = clamped;
  steep_out = steep;
}

// Stage 3, Mindlin's cap at shear_max; counts the sliding contacts (with
// kCounted, those marked in b.counted).
template <class Model, bool kCounted>
inline std::size_t cap(PackedPairs& b, std::size_t count, bool tangential) {
  using Eval = model::PairEvaluator<Model>;
  const std::uint64_t* __restrict counted_of = b.counted.data();
  const double* __restrict new_shear_x_of = b.new_shear_x.data();
  const double* __restrict new_shear_y_of = b.new_shear_y.data();
  const double* __restrict new_shear_z_of = b.new_shear_z.data();
  const double* __restrict shear_max_of = b.shear_max.data();
  const std::uint64_t* __restrict contact_of = b.contact.data();
  double* __restrict cap_scale_of = b.cap_scale.data();
  double* __restrict slack_of = b.slack.data();
  double* __restrict inv_len_of = b.inv_len.data();
  std::size_t sliding = 0;
#pragma omp simd reduction(+ : sliding)
  for (std::size_t q = 0; q < count; ++q) {
    const model::Cap<double> c =
        Eval::cap(Vec3{new_shear_x_of[q], new_shear_y_of[q], new_shear_z_of[q]}, shear_max_of[q],
                  (contact_of[q] != 0) & tangential);
    cap_scale_of[q] = c.cap.scale;
    slack_of[q] = c.cap.slack;
    inv_len_of[q] = c.cap.inv_len;
    sliding += (c.sliding ? 1 : 0) & (kCounted ? counted_of[q] : 1);
  }
  return sliding;
}

// Stage 4, Mindlin's force (eq. 6), and the pair's outputs: the force on i,
// the torque arm, the new shear.
template <class Model, class Consts>
inline void outputs(PackedPairs& b, std::size_t count, const Consts& consts, bool tangential) {
  using Eval = model::PairEvaluator<Model>;
  const double* __restrict cap_scale_of = b.cap_scale.data();
  const double* __restrict slack_of = b.slack.data();
  const double* __restrict inv_len_of = b.inv_len.data();
  const double* __restrict fn_of = b.fn.data();
  const double* __restrict f_normal_of = b.f_normal.data();
  const double* __restrict n_x = b.nx.data();
  const double* __restrict n_y = b.ny.data();
  const double* __restrict n_z = b.nz.data();
  const std::uint64_t* __restrict contact_of = b.contact.data();
  double* __restrict new_shear_x_of = b.new_shear_x.data();
  double* __restrict new_shear_y_of = b.new_shear_y.data();
  double* __restrict new_shear_z_of = b.new_shear_z.data();
  double* __restrict fx = b.fx.data();
  double* __restrict fy = b.fy.data();
  double* __restrict fz = b.fz.data();
  double* __restrict ax = b.ax.data();
  double* __restrict ay = b.ay.data();
  double* __restrict az = b.az.data();
#pragma omp simd
  for (std::size_t q = 0; q < count; ++q) {
    const auto& c = consts.at(q);
    const model::Outputs<double> o =
        Eval::outputs(c, Vec3{new_shear_x_of[q], new_shear_y_of[q], new_shear_z_of[q]},
                      {cap_scale_of[q], slack_of[q], inv_len_of[q]}, fn_of[q], f_normal_of[q],
                      Vec3{n_x[q], n_y[q], n_z[q]}, (contact_of[q] != 0) & tangential);
    new_shear_x_of[q] = o.shear.x;
    new_shear_y_of[q] = o.shear.y;
    new_shear_z_of[q] = o.shear.z;
    fx[q] = o.force.x;
    fy[q] = o.force.y;
    fz[q] = o.force.z;
    ax[q] = o.arm.x;
    ay[q] = o.arm.y;
    az[q] = o.arm.z;
  }
}

}  // namespace kernel

// The kernel over a block of `count` packed pairs (a multiple of
// kKernelPad). Returns the number of pairs whose tilt reached kTiltSeries
// (always 0 with kExactTilt); the caller then runs the block again with
// kExactTilt, which gives those pairs the exact form and the others the same
// series, and keeps only that run's outputs and counts. With a normal part
// that holds contacts past touching, `contact_before` is the list's contact
// flags of last step, by entry. With kCounted, the counts take only the
// pairs marked in b.counted.
template <class Model, bool kExactTilt, bool kCounted = false, class Consts>
inline std::size_t contact_kernel(PackedPairs& b, std::size_t count, const Consts& constants,
                                  KernelCounts& counts,
                                  const std::uint8_t* contact_before = nullptr) {
  const Consts consts = constants;  // a local: no store in the loops can change it
  std::size_t steep = 0;
  if constexpr (Model::Normal::kHoldsPastTouching) {
    for (std::size_t q = 0; q < count; ++q) b.was_contact[q] = contact_before[b.entry[q]];
  }
  kernel::frame<Model, kCounted>(b, count, consts, counts.contacts, counts.max_overlap_ratio);
  kernel::normal_and_turn<Model, kExactTilt, kCounted>(b, count, consts, counts.vdw_pairs,
                                                       counts.clamped, steep);
  // The switch, the same for every pair: a local, read once.
  const bool tangential = consts.at(0).tangential.tangential;
  counts.sliding = kernel::cap<Model, kCounted>(b, count, tangential);
  kernel::outputs<Model>(b, count, consts, tangential);
  return steep;
}

}  // namespace finepack
