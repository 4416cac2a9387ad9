// The first pass of the pair finder for a dilute block with vdW
// (force_pipeline.cpp): it finds the pairs in range and splits them, those
// that may touch for the full kernel (contact_kernel.hpp), the others, apart
// and without history, for the apart kernel (apart_pairs.hpp). Two forms
// with the same results: one entry at a time, and on machines with AVX2
// four at a time (a test compares them).
#pragma once

#include <bit>
#include <cstdint>

#include "engine/apart_pairs.hpp"
#include "engine/avx2_lanes.hpp"
#include "engine/contact_kernel.hpp"
#include "engine/pair_finder.hpp"

namespace finepack {

// The pairs in range among entries [base, end) (find_in_range's test, and
// its forgetting of histories that left range), each sent where it belongs
// in one pass: those that may touch (touching last step, or not clearly
// apart now) into `pk`, with their entries and separations (their motion
// and history come in a second pass, pack_motion_of), the others into
// `apart`. Both in entry order, and `apart.entry` and `apart.source`
// record, per pair in range in entry order, its entry and which array
// holds it.
//
// "Clearly apart": |d|^2 >= (R_i + R_j)^2 (1 + 1e-12). The kernel's
// touching test is R_i + R_j - sqrt(|d|^2) > 0 with the same |d|^2; the
// margin, far above the few ulps by which the rounded square and root can
// move, makes sure that no pair the kernel would call touching is split off.
// A pair that did not touch last step has no history (the kernel zeroes it
// when a contact ends, and a new list entry starts without one).
struct SplitCounts {
  std::uint32_t pairs = 0;    // in range, both kinds
  std::uint32_t contact = 0;  // those that may touch, in pk
  std::uint32_t apart = 0;    // those clearly apart, in `apart`
};

inline constexpr double kApartMargin = 1.0 + 1e-12;

// The pointers find_and_split writes through, as locals (see PackedInputs).
struct SplitOutputs {
  std::uint32_t* entry;  // pk's: the pairs that may touch
  double *dx, *dy, *dz;
  double *adx, *ady, *adz, *ari, *arj;   // the apart pairs'
  std::uint32_t *merged_entry, *source;  // per pair in range, both kinds
  SplitOutputs(PackedPairs& pk, ApartPairs& apart)
      : entry(pk.entry.data()),
        dx(pk.dx.data()),
        dy(pk.dy.data()),
        dz(pk.dz.data()),
        adx(apart.dx.data()),
        ady(apart.dy.data()),
        adz(apart.dz.data()),
        ari(apart.ri.data()),
        arj(apart.rj.data()),
        merged_entry(apart.entry.data()),
        source(apart.source.data()) {}
};

// One entry at a time, from `counts` on: the form for the last entries of a
// block that do not fill four, and for machines without AVX2.
inline void find_and_split_scalar(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                                  const SplitOutputs& out, SplitCounts& counts) {
  const EntryArrays local = e;
  for (std::uint32_t k = base; k < end; ++k) {
    const std::uint32_t i = local.row_of[k], j = local.partner[k];
    const auto [dx, dy, dz] = entry_separation(local, i, j);
    const double ri = local.radius[i], rj = local.radius[j];
    const double touch = ri + rj;
    const double cut = touch + local.reach;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (!(r2 < cut * cut)) {
      if (local.contact[k]) {  // touched last step, out of range now: forget the history
        local.contact[k] = 0;
        local.shear[k] = Vec3{};
      }
      continue;
    }
    out.merged_entry[counts.pairs] = k;
    if (local.contact[k] == 0 && r2 >= touch * touch * kApartMargin) {
      out.adx[counts.apart] = dx, out.ady[counts.apart] = dy, out.adz[counts.apart] = dz;
      out.ari[counts.apart] = ri, out.arj[counts.apart] = rj;
      out.source[counts.pairs] = ApartPairs::kApart | counts.apart;
      ++counts.apart;
    } else {
      out.entry[counts.contact] = k;
      out.dx[counts.contact] = dx, out.dy[counts.contact] = dy, out.dz[counts.contact] = dz;
      out.source[counts.pairs] = counts.contact;
      ++counts.contact;
    }
    ++counts.pairs;
  }
}

#if defined(__AVX2__)
namespace avx2 {

// Per 4-bit mask of lanes, each lane's rank among the set lanes below it,
// and each lane as all ones where set: where a lane's record goes.
struct LaneRanks {
  __m128i rank[16], set[16];
  LaneRanks() {
    for (int mask = 0; mask < 16; ++mask) {
      alignas(16) std::int32_t r[4], s[4];
      for (int lane = 0; lane < 4; ++lane) {
        r[lane] = std::popcount(static_cast<unsigned>(mask & ((1 << lane) - 1)));
        s[lane] = (mask >> lane) & 1 ? -1 : 0;
      }
      rank[mask] = _mm_load_si128(reinterpret_cast<const __m128i*>(r));
      set[mask] = _mm_load_si128(reinterpret_cast<const __m128i*>(s));
    }
  }
};

// find_and_split_scalar, four entries at a time: each output array gets one
// store of four lanes per four entries, the lanes of its kind first.
inline SplitCounts find_and_split(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                                  PackedPairs& pk, ApartPairs& apart) {
  static const CompactTable table;
  static const LaneRanks ranks;
  const SplitOutputs out(pk, apart);
  const std::uint32_t* const row_of = e.row_of;
  const std::uint32_t* const partner = e.partner;
  Vec3* const shear = e.shear;
  std::uint8_t* const contact = e.contact;
  // Local copies: the stores below may alias anything read through e, and
  // GCC reloaded these for every four entries.
  const Vec3* const x = e.x;
  const double* const radius = e.radius;
  const ImageLanes image_x(e.lx), image_y(e.ly);
  const __m256d reach = _mm256_set1_pd(e.reach), margin = _mm256_set1_pd(kApartMargin);
  const __m128i apart_flag = _mm_set1_epi32(static_cast<int>(ApartPairs::kApart));
  SplitCounts counts;
  std::uint32_t k = base;
  for (; k + 4 <= end; k += 4) {
    const FourEntries f = four_entries(row_of, partner, k, x, radius, image_x, image_y);
    const __m256d dx = f.dx, dy = f.dy, dz = f.dz, ri = f.ri, rj = f.rj, r2 = f.r2;
    const __m256d touch = _mm256_add_pd(ri, rj);
    const __m256d cut = _mm256_add_pd(touch, reach);
    const unsigned in = static_cast<unsigned>(
        _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_mul_pd(cut, cut), _CMP_LT_OQ)));
    const unsigned clear = static_cast<unsigned>(_mm256_movemask_pd(
        _mm256_cmp_pd(r2, _mm256_mul_pd(_mm256_mul_pd(touch, touch), margin), _CMP_GE_OQ)));
    const unsigned held_lanes = flag_lanes(contact + k);  // in contact last step
    const unsigned apart_lanes = in & clear & ~held_lanes, contact_lanes = in & ~apart_lanes;

    const __m256i to_contact = table.index[contact_lanes], to_apart = table.index[apart_lanes];
    store_compacted(out.dx + counts.contact, dx, to_contact);
    store_compacted(out.dy + counts.contact, dy, to_contact);
    store_compacted(out.dz + counts.contact, dz, to_contact);
    store_compacted(out.adx + counts.apart, dx, to_apart);
    store_compacted(out.ady + counts.apart, dy, to_apart);
    store_compacted(out.adz + counts.apart, dz, to_apart);
    store_compacted(out.ari + counts.apart, ri, to_apart);
    store_compacted(out.arj + counts.apart, rj, to_apart);
    const __m128i entries =
        _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)), _mm_setr_epi32(0, 1, 2, 3));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out.entry + counts.contact),
                     _mm_shuffle_epi8(entries, table.entry_bytes[contact_lanes]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out.merged_entry + counts.pairs),
                     _mm_shuffle_epi8(entries, table.entry_bytes[in]));
    // Each lane's place in its kind's arrays, the apart ones flagged.
    const __m128i in_contact =
        _mm_add_epi32(_mm_set1_epi32(static_cast<int>(counts.contact)), ranks.rank[contact_lanes]);
    const __m128i in_apart = _mm_or_si128(
        apart_flag,
        _mm_add_epi32(_mm_set1_epi32(static_cast<int>(counts.apart)), ranks.rank[apart_lanes]));
    const __m128i source = _mm_blendv_epi8(in_contact, in_apart, ranks.set[apart_lanes]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out.source + counts.pairs),
                     _mm_shuffle_epi8(source, table.entry_bytes[in]));

    const unsigned forget = held_lanes & ~in;  // touched last step, out of range now (rare)
    if (forget != 0) {
      for (std::uint32_t q = 0; q < 4; ++q) {
        if ((forget >> q) & 1u) {
          contact[k + q] = 0;
          shear[k + q] = Vec3{};
        }
      }
    }
    counts.pairs += static_cast<std::uint32_t>(std::popcount(in));
    counts.contact += static_cast<std::uint32_t>(std::popcount(contact_lanes));
    counts.apart += static_cast<std::uint32_t>(std::popcount(apart_lanes));
  }
  find_and_split_scalar(e, k, end, out, counts);
  return counts;
}

}  // namespace avx2
#endif

// The pairs in range, split and packed: the pairs that may touch in pk
// with their motion and history for contact_kernel, the others in `apart`
// for apart_kernel. The four-wide form where it exists.
inline SplitCounts find_and_split(const EntryArrays& e, std::uint32_t base, std::uint32_t end,
                                  PackedPairs& pk, ApartPairs& apart) {
#if defined(__AVX2__)
  const SplitCounts counts = avx2::find_and_split(e, base, end, pk, apart);
#else
  SplitCounts counts;
  find_and_split_scalar(e, base, end, SplitOutputs(pk, apart), counts);
#endif
  pack_motion_of(e, pk, counts.contact);
  return counts;
}

}  // namespace finepack
