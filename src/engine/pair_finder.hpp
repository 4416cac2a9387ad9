// The first stage of the stepping force evaluation (force_pipeline.cpp):
// of a block's Verlet list entries, find the pairs in range (touching or
// inside the vdW cut-off) and pack what the kernel reads for them into
// PackedPairs' contiguous arrays, in entry order; and after the kernel,
// write the pairs' new histories back to their entries.
//
// Two forms with the same arithmetic, lane for lane, so the same bits (a
// test compares them): a scalar loop, and on machines with AVX2 one that
// takes four entries at a time. The scalar loop runs about 125 instructions
// per entry, a third of them address arithmetic and reloads of the 23
// pointers it needs; the four-wide form gathers each particle's vectors with
// 16- and 8-byte loads, computes with four lanes and stores each packed
// array once per four entries. A dilute block (most entries out of range)
// takes two passes, both ways: the four-wide first pass finds the pairs and
// packs their separations, a second packs the motion of those found.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"
#include "engine/avx2_lanes.hpp"
#include "engine/contact_kernel.hpp"

namespace finepack {

// What the finder reads and writes besides the packed arrays.
struct EntryArrays {
  const std::uint32_t* row_of;   // per entry, its row i
  const std::uint32_t* partner;  // per entry, its partner j
  const Vec3 *x, *v, *w;
  const double* radius;
  double lx, ly, reach;
  Vec3* shear;  // per entry: forgotten when a pair leaves range
  std::uint8_t* contact;
};

// x_i - x_j for entry row i and partner j, to the nearest image across the
// periodic sides.
inline Vec3 entry_separation(const EntryArrays& e, std::uint32_t i, std::uint32_t j) {
  return {Domain::nearest_image_in_box(e.x[i].x - e.x[j].x, e.lx),
          Domain::nearest_image_in_box(e.x[i].y - e.x[j].y, e.ly), e.x[i].z - e.x[j].z};
}

// PackedPairs' input arrays as raw pointers, for the loops that fill them:
// a local of this type is held in registers, while through the views every
// byte store to the list's flags (which may alias anything) would make the
// compiler reload every data pointer.
struct PackedInputs {
  std::uint32_t* entry;
  double *dx, *dy, *dz, *ri, *rj, *dvx, *dvy, *dvz, *cwx, *cwy, *cwz, *shear_x, *shear_y, *shear_z;
  explicit PackedInputs(PackedPairs& pk)
      : entry(pk.entry.data()),
        dx(pk.dx.data()),
        dy(pk.dy.data()),
        dz(pk.dz.data()),
        ri(pk.ri.data()),
        rj(pk.rj.data()),
        dvx(pk.dvx.data()),
        dvy(pk.dvy.data()),
        dvz(pk.dvz.data()),
        cwx(pk.cwx.data()),
        cwy(pk.cwy.data()),
        cwz(pk.cwz.data()),
        shear_x(pk.shear_x.data()),
        shear_y(pk.shear_y.data()),
        shear_z(pk.shear_z.data()) {}
};

// What the kernel reads of a pair's motion and history, for entry k of
// row i and partner j, into packed slot a.
inline void pack_motion(const PackedInputs& out, const EntryArrays& e, std::uint32_t a,
                        std::uint32_t k, std::uint32_t i, std::uint32_t j) {
  const double ri = e.radius[i], rj = e.radius[j];
  out.ri[a] = ri, out.rj[a] = rj;
  out.dvx[a] = e.v[i].x - e.v[j].x, out.dvy[a] = e.v[i].y - e.v[j].y,
  out.dvz[a] = e.v[i].z - e.v[j].z;
  out.cwx[a] = ri * e.w[i].x + rj * e.w[j].x;
  out.cwy[a] = ri * e.w[i].y + rj * e.w[j].y;
  out.cwz[a] = ri * e.w[i].z + rj * e.w[j].z;
  out.shear_x[a] = e.shear[k].x, out.shear_y[a] = e.shear[k].y, out.shear_z[a] = e.shear[k].z;
}

// The pairs in range among entries [base, end) into `pk` from position
// `pairs` on, in entry order: their entries and separations, and with
// kPackAll also their motion and history (one pass; worth it when most
// entries are in range). Returns the new number of pairs. Every entry is
// written at the next position, which advances only for those in range (no
// branch), so one out of range is overwritten by the next.
template <bool kPackAll>
std::uint32_t find_in_range_scalar(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                                   PackedPairs& pk, std::uint32_t pairs = 0) {
  // Raw pointers and local copies: the byte store to `contact` may alias
  // anything, and would otherwise make the compiler reload every vector's
  // data pointer and every field of `e`.
  const PackedInputs out(pk);
  const EntryArrays local = e;
  const double* const radius = e.radius;
  const std::uint32_t* const row_of = e.row_of;
  const std::uint32_t* const partner = e.partner;
  Vec3* const shear = e.shear;
  std::uint8_t* const contact = e.contact;
  const double reach = e.reach;
  for (std::uint32_t k = base; k < end; ++k) {  // one loop: no row ends to mispredict
    const std::uint32_t i = row_of[k], j = partner[k];
    const auto [dx, dy, dz] = entry_separation(local, i, j);
    const double cut = radius[i] + radius[j] + reach;
    const bool in_range = dx * dx + dy * dy + dz * dz < cut * cut;
    out.entry[pairs] = k;
    out.dx[pairs] = dx, out.dy[pairs] = dy, out.dz[pairs] = dz;
    if constexpr (kPackAll) pack_motion(out, local, pairs, k, i, j);
    // Arithmetic, not a branch (which mispredicts when many entries are
    // out of range).
    const std::uint32_t in = static_cast<std::uint32_t>(in_range);
    if (contact[k] > in) {  // touched last step, out of range now: forget the history
      contact[k] = 0;
      shear[k] = Vec3{};
    }
    pairs += in;
  }
  return pairs;
}

// pack_motion for pairs [from, pairs) of those that a first pass left in pk.
inline void pack_motion_of_scalar(const EntryArrays& e, PackedPairs& pk, std::uint32_t from,
                                  std::uint32_t pairs) {
  const PackedInputs out(pk);
  const EntryArrays local = e;
  for (std::uint32_t a = from; a < pairs; ++a) {
    const std::uint32_t k = out.entry[a];
    pack_motion(out, local, a, k, local.row_of[k], local.partner[k]);
  }
}

// The kernel's new histories back to the pairs' list entries (the
// inverse of the packing), pairs [from, pairs) of `pk`.
inline void write_back_history_scalar(const PackedPairs& pk, std::uint32_t from,
                                      std::uint32_t pairs, Vec3* shear, std::uint8_t* contact) {
  // Local pointers: through pk's views, every byte store made the compiler
  // reload all four data pointers.
  const std::uint32_t* const entry_of = pk.entry.data();
  const double *const new_x = pk.new_shear_x.data(), *const new_y = pk.new_shear_y.data(),
                      *const new_z = pk.new_shear_z.data();
  const std::uint64_t* const contact_now = pk.contact.data();
  for (std::uint32_t a = from; a < pairs; ++a) {
    const std::uint32_t k = entry_of[a];
    shear[k] = {new_x[a], new_y[a], new_z[a]};
    contact[k] = static_cast<std::uint8_t>(contact_now[a]);
  }
}

#if defined(__AVX2__)
namespace avx2 {

// For each 4-bit mask of lanes in range, the float-lane indices that move
// those lanes, in order, to the front (the rest: lane 0, overwritten later).
// `index` moves doubles (pairs of float lanes), `entry_bytes` moves four
// 32-bit entries (bytes, for a 16-byte shuffle).
struct CompactTable {
  __m256i index[16];
  __m128i entry_bytes[16];
  CompactTable() {
    for (int mask = 0; mask < 16; ++mask) {
      alignas(32) std::int32_t lanes[8] = {0, 1, 0, 1, 0, 1, 0, 1};
      alignas(16) std::int8_t bytes[16] = {};
      int to = 0;
      for (int lane = 0; lane < 4; ++lane) {
        if (mask & (1 << lane)) {
          lanes[2 * to] = 2 * lane;
          lanes[2 * to + 1] = 2 * lane + 1;
          for (int b = 0; b < 4; ++b) bytes[4 * to + b] = static_cast<std::int8_t>(4 * lane + b);
          ++to;
        }
      }
      index[mask] = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes));
      entry_bytes[mask] = _mm_load_si128(reinterpret_cast<const __m128i*>(bytes));
    }
  }
};

inline void store_compacted(double* to, __m256d lanes, __m256i index) {
  _mm256_storeu_pd(to, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(lanes), index)));
}

// pack_motion for four pairs (rows i, partners j, radii ri and rj, the
// entries' histories from `history()`): each packed array's four lanes go
// through `store`, compacted in the finder's one pass, in order in the
// second pass. The histories are loaded last: loaded before the motion,
// they hold registers that the motion needs, and the finder spills.
template <class History, class Store>
inline void store_motion(const PackedInputs& out, const Vec3* v, const Vec3* w,
                         const std::array<std::uint32_t, 4>& i,
                         const std::array<std::uint32_t, 4>& j, __m256d ri, __m256d rj,
                         History history, Store store) {
  store(out.ri, ri);
  store(out.rj, rj);
  const Vec3Lanes vi = gather(v, i[0], i[1], i[2], i[3]), vj = gather(v, j[0], j[1], j[2], j[3]);
  store(out.dvx, _mm256_sub_pd(vi.x, vj.x));
  store(out.dvy, _mm256_sub_pd(vi.y, vj.y));
  store(out.dvz, _mm256_sub_pd(vi.z, vj.z));
  const Vec3Lanes wi = gather(w, i[0], i[1], i[2], i[3]), wj = gather(w, j[0], j[1], j[2], j[3]);
  store(out.cwx, _mm256_add_pd(_mm256_mul_pd(ri, wi.x), _mm256_mul_pd(rj, wj.x)));
  store(out.cwy, _mm256_add_pd(_mm256_mul_pd(ri, wi.y), _mm256_mul_pd(rj, wj.y)));
  store(out.cwz, _mm256_add_pd(_mm256_mul_pd(ri, wi.z), _mm256_mul_pd(rj, wj.z)));
  const Vec3Lanes s = history();
  store(out.shear_x, s.x);
  store(out.shear_y, s.y);
  store(out.shear_z, s.z);
}

// Entries k .. k + 3: their rows and partners, the separations x_i - x_j
// (nearest image), the radii and the squared distances, one lane per entry.
// Both four-wide first passes (find_in_range here, find_and_split in
// apart_finder.hpp) start from it.
struct FourEntries {
  std::array<std::uint32_t, 4> i, j;
  __m256d dx, dy, dz, ri, rj, r2;
};

[[gnu::always_inline]] inline FourEntries four_entries(
    const std::uint32_t* row_of, const std::uint32_t* partner, std::uint32_t k, const Vec3* x,
    const double* radius, const ImageLanes& image_x, const ImageLanes& image_y) {
  FourEntries f;
  f.i = {row_of[k], row_of[k + 1], row_of[k + 2], row_of[k + 3]};
  f.j = {partner[k], partner[k + 1], partner[k + 2], partner[k + 3]};
  const Vec3Lanes xi = gather(x, f.i[0], f.i[1], f.i[2], f.i[3]);
  const Vec3Lanes xj = gather(x, f.j[0], f.j[1], f.j[2], f.j[3]);
  f.dx = nearest_image_select(_mm256_sub_pd(xi.x, xj.x), image_x);
  f.dy = nearest_image_select(_mm256_sub_pd(xi.y, xj.y), image_y);
  f.dz = _mm256_sub_pd(xi.z, xj.z);
  f.ri = gather(radius, f.i[0], f.i[1], f.i[2], f.i[3]);
  f.rj = gather(radius, f.j[0], f.j[1], f.j[2], f.j[3]);
  f.r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(f.dx, f.dx), _mm256_mul_pd(f.dy, f.dy)),
                       _mm256_mul_pd(f.dz, f.dz));
  return f;
}

// find_in_range_scalar, four entries at a time; the last entries of the
// block that do not fill four go through the scalar loop. Each packed array
// gets one store of four lanes per four entries, starting at the next
// position: the lanes in range first, so those out of range are overwritten.
template <bool kPackAll>
std::uint32_t find_in_range(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                            PackedPairs& pk) {
  static const CompactTable table;
  const PackedInputs out(pk);
  const std::uint32_t* const row_of = e.row_of;
  const std::uint32_t* const partner = e.partner;
  Vec3* const shear = e.shear;
  std::uint8_t* const contact = e.contact;
  // Local copies: the stores below may alias anything read through e, and
  // GCC reloaded these for every four entries.
  const Vec3 *const x = e.x, *const v = e.v, *const w = e.w;
  const double* const radius = e.radius;
  const ImageLanes image_x(e.lx), image_y(e.ly);
  const __m256d reach = _mm256_set1_pd(e.reach);
  std::uint32_t pairs = 0;
  std::uint32_t k = base;
  for (; k + 4 <= end; k += 4) {
    const FourEntries f = four_entries(row_of, partner, k, x, radius, image_x, image_y);
    const __m256d dx = f.dx, dy = f.dy, dz = f.dz, ri = f.ri, rj = f.rj, r2 = f.r2;
    const __m256d cut = _mm256_add_pd(_mm256_add_pd(ri, rj), reach);
    const int in = _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_mul_pd(cut, cut), _CMP_LT_OQ));
    const __m256i index = table.index[in];
    store_compacted(out.dx + pairs, dx, index);
    store_compacted(out.dy + pairs, dy, index);
    store_compacted(out.dz + pairs, dz, index);
    if constexpr (kPackAll) {
      // The entries' histories: k .. k + 3, 96 contiguous bytes.
      store_motion(
          out, v, w, f.i, f.j, ri, rj, [&] { return load_consecutive(shear + k); },
          [&](double* to, __m256d lanes) { store_compacted(to + pairs, lanes, index); });
    }
    const __m128i entries =
        _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)), _mm_setr_epi32(0, 1, 2, 3));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out.entry + pairs),
                     _mm_shuffle_epi8(entries, table.entry_bytes[in]));
    // Touched last step, out of range now: forget the history (rare).
    const std::uint32_t held_lanes = flag_lanes(contact + k);  // in contact last step
    const std::uint32_t forget = held_lanes & ~static_cast<std::uint32_t>(in);
    if (forget != 0) {
      for (std::uint32_t q = 0; q < 4; ++q) {
        if ((forget >> q) & 1u) {
          contact[k + q] = 0;
          shear[k + q] = Vec3{};
        }
      }
    }
    pairs += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(in)));
  }
  return find_in_range_scalar<kPackAll>(e, k, end, pk, pairs);
}

// pack_motion_of_scalar, four pairs at a time: the packed slots are
// consecutive, so each array gets one store of four lanes instead of four
// (a dilute fall with vdW packs its contact pairs so).
inline void pack_motion_of(const EntryArrays& e, PackedPairs& pk, std::uint32_t pairs) {
  const PackedInputs out(pk);
  const std::uint32_t* const row_of = e.row_of;
  const std::uint32_t* const partner = e.partner;
  const Vec3 *const v = e.v, *const w = e.w, *const shear = e.shear;
  const double* const radius = e.radius;
  std::uint32_t a = 0;
  for (; a + 4 <= pairs; a += 4) {
    const std::uint32_t k0 = out.entry[a], k1 = out.entry[a + 1], k2 = out.entry[a + 2],
                        k3 = out.entry[a + 3];
    const std::uint32_t i0 = row_of[k0], i1 = row_of[k1], i2 = row_of[k2], i3 = row_of[k3];
    const std::uint32_t j0 = partner[k0], j1 = partner[k1], j2 = partner[k2], j3 = partner[k3];
    const __m256d ri = gather(radius, i0, i1, i2, i3), rj = gather(radius, j0, j1, j2, j3);
    store_motion(
        out, v, w, {i0, i1, i2, i3}, {j0, j1, j2, j3}, ri, rj,
        [&] { return gather(shear, k0, k1, k2, k3); },
        [&](double* to, __m256d lanes) { _mm256_storeu_pd(to + a, lanes); });
  }
  pack_motion_of_scalar(e, pk, a, pairs);
}

// write_back_history_scalar, four pairs at a time where their entries are
// consecutive (most groups in a settled bed): their histories are 96
// contiguous bytes, three stores instead of eight, and their four flags
// one store instead of four.
inline void write_back_history(const PackedPairs& pk, std::uint32_t pairs, Vec3* shear,
                               std::uint8_t* contact) {
  const std::uint32_t* const entry_of = pk.entry.data();
  const double *const new_x = pk.new_shear_x.data(), *const new_y = pk.new_shear_y.data(),
                      *const new_z = pk.new_shear_z.data();
  const std::uint64_t* const contact_now = pk.contact.data();
  std::uint32_t a = 0;
  for (; a + 4 <= pairs; a += 4) {
    const std::uint32_t k = entry_of[a];
    if (entry_of[a + 3] == k + 3) {
      store_consecutive(shear + k, {_mm256_loadu_pd(new_x + a), _mm256_loadu_pd(new_y + a),
                                    _mm256_loadu_pd(new_z + a)});
      const std::uint32_t flags =
          static_cast<std::uint32_t>(contact_now[a] | contact_now[a + 1] << 8 |
                                     contact_now[a + 2] << 16 | contact_now[a + 3] << 24);
      std::memcpy(contact + k, &flags, sizeof flags);
    } else {
      write_back_history_scalar(pk, a, a + 4, shear, contact);
    }
  }
  write_back_history_scalar(pk, a, pairs, shear, contact);
}

}  // namespace avx2
#endif

// pack_motion_of_scalar over all `pairs`, the four-wide form where it exists.
inline void pack_motion_of(const EntryArrays& e, PackedPairs& pk, std::uint32_t pairs) {
#if defined(__AVX2__)
  avx2::pack_motion_of(e, pk, pairs);
#else
  pack_motion_of_scalar(e, pk, 0, pairs);
#endif
}

// The four-wide form where it exists.
inline void write_back_history(const PackedPairs& pk, std::uint32_t pairs, Vec3* shear,
                               std::uint8_t* contact) {
#if defined(__AVX2__)
  avx2::write_back_history(pk, pairs, shear, contact);
#else
  write_back_history_scalar(pk, 0, pairs, shear, contact);
#endif
}

// find_in_range_scalar's result, the four-wide form where it exists.
template <bool kPackAll>
std::uint32_t find_in_range(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                            PackedPairs& pk) {
#if defined(__AVX2__)
  return avx2::find_in_range<kPackAll>(e, base, end, pk);
#else
  return find_in_range_scalar<kPackAll>(e, base, end, pk);
#endif
}

// The pairs in range, packed for the kernel: in one pass with kPackAll
// (find_in_range), otherwise a first pass that finds them and packs their
// separations, then a second for the motion and history of those found (a
// dilute fall, where most entries are out of range). Both give the same
// packed arrays.
template <bool kPackAll>
std::uint32_t find_and_pack(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                            PackedPairs& pk) {
  const std::uint32_t pairs = find_in_range<kPackAll>(e, base, end, pk);
  if constexpr (!kPackAll) pack_motion_of(e, pk, pairs);
  return pairs;
}

}  // namespace finepack
