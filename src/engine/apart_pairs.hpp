// The pairs of a block that are apart, inside the vdW cut-off, and had no
// contact last step: in a dilute fall most pairs in range are of this kind
// (in the peers' fall at the paper's cut-off, with the Hamaker constant
// turned down so that the trajectory is the fall without vdW, 16.2 million
// pair-steps in range against 1.45 million in contact; with cohesion about
// half of 27 million). Their whole result is the Hamaker
// force along the normal: no Hertz, no history, no torque. The full kernel
// (contact_kernel.hpp) gives them that too, after computing everything else
// to zero, and the finder first gathers their motion and history for it.
//
// Here they are split off after the finder's first pass and get a kernel of
// their own, with the full kernel's arithmetic for what they need, so the
// same bits: the normal from the same merged division (the history's
// length factor is 1 for them, an exact product) and the same Hamaker
// expression (hamaker_force). The full kernel's terms for such a pair
// differ from these only in zeros' signs (its tangential force is +-0), and
// adding +-0 to a particle's sums, which start at +0, changes no bit.
//
// The sums must still take every pair in falling entry order (the order
// that makes results independent of threads), so the split records, per
// pair in entry order, which of the two term arrays holds its record.
#pragma once

#include <cmath>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "engine/contact_kernel.hpp"
#include "engine/pair_finder.hpp"

namespace finepack {

struct ApartPairs {
  // In, per apart pair: separation x_i - x_j (minimum image) and radii.
  std::span<double> dx, dy, dz, ri, rj;
  // Out, per apart pair: its terms record as pair_terms() writes it
  // (pair_terms.hpp): the force on i, then zeros (no torque arm, |Fn| = 0).
  std::span<double> terms;
  // Per pair of the block in entry order, both kinds: its list entry and
  // where its record is (kApart set: this array; else the full kernel's).
  std::span<std::uint32_t> entry, source;
  static constexpr std::uint32_t kApart = 1u << 31;

  void reserve_for(std::size_t pairs) {
    if (capacity_ >= pairs) return;
    capacity_ = block_capacity(pairs);
    std::span<double>* const arrays[] = {&dx, &dy, &dz, &ri, &rj};
    lay_out_block_arrays(storage_, arrays, terms, capacity_);
    index_storage_.assign(2 * capacity_, 0);
    entry = {index_storage_.data(), capacity_};
    source = {index_storage_.data() + capacity_, capacity_};
  }

  // Pads the apart pairs to whole vectors with spheres 10 m apart (outside
  // any cut-off: zero force), as PackedPairs::pad does; returns the count.
  std::size_t pad(std::size_t pairs) {
    const std::size_t padded = (pairs + kKernelPad - 1) / kKernelPad * kKernelPad;
    for (std::size_t a = pairs; a < padded; ++a) {
      dx[a] = 10.0, dy[a] = 0.0, dz[a] = 0.0;
      ri[a] = rj[a] = 1.0;
    }
    return padded;
  }

 private:
  std::size_t capacity_ = 0;
  std::vector<double> storage_;
  std::vector<std::uint32_t> index_storage_;
};

// Of the `pairs` pairs that find_in_range<false> left in pk (entries
// and separations), those that may touch (touching last step, or not
// clearly apart now) stay in pk, moved to its front with their motion and
// history packed, for contact_kernel; the others go to `apart`. Returns the
// number that stay; `apart_count` gets the others'.
//
// "Clearly apart": |d|^2 >= (R_i + R_j)^2 (1 + 1e-12). The kernel's
// touching test is R_i + R_j - sqrt(|d|^2) > 0 with the same |d|^2; the
// margin, far above the few ulps by which the rounded square and root can
// move, makes sure that no pair the kernel would call touching is split off.
// A pair that did not touch last step has no history (the kernel zeroes it
// when a contact ends, and a new list entry starts without one).
inline std::uint32_t split_off_apart(const EntryArrays& e, PackedPairs& pk, std::uint32_t pairs, ApartPairs& apart,
                                     std::uint32_t& apart_count) {
  constexpr double kApartMargin = 1.0 + 1e-12;
  const PackedInputs out(pk);
  const EntryArrays local = e;
  double *const adx = apart.dx.data(), *const ady = apart.dy.data(), *const adz = apart.dz.data();
  double *const ari = apart.ri.data(), *const arj = apart.rj.data();
  std::uint32_t *const merged_entry = apart.entry.data(), *const source = apart.source.data();
  std::uint32_t contact = 0, apart_n = 0;
  for (std::uint32_t a = 0; a < pairs; ++a) {
    const std::uint32_t k = out.entry[a], i = local.row_of[k], j = local.partner[k];
    const double dx = out.dx[a], dy = out.dy[a], dz = out.dz[a];
    const double ri = local.radius[i], rj = local.radius[j];
    const double touch = ri + rj;
    merged_entry[a] = k;
    const bool is_apart = local.touching[k] == 0 && dx * dx + dy * dy + dz * dz >= touch * touch * kApartMargin;
    // A branch: writing both kinds and advancing one position (no branch)
    // measured 3% slower on the peers' fall with vdW.
    if (is_apart) {
      adx[apart_n] = dx, ady[apart_n] = dy, adz[apart_n] = dz;
      ari[apart_n] = ri, arj[apart_n] = rj;
      source[a] = ApartPairs::kApart | apart_n;
      ++apart_n;
    } else {  // contact <= a: this slot's values were read above
      out.entry[contact] = k;
      out.dx[contact] = dx, out.dy[contact] = dy, out.dz[contact] = dz;
      pack_motion(out, local, contact, k, i, j);
      source[a] = contact;
      ++contact;
    }
  }
  apart_count = apart_n;
  return contact;
}

// The Hamaker force of apart pairs (count a multiple of kKernelPad: see
// pad()) into their terms records; returns how many are inside the cut-off
// (the kernel's vdw_pairs). The arithmetic of contact_kernel for a pair that
// does not touch and has no history, step for step.
inline std::size_t apart_kernel(ApartPairs& b, std::size_t count, const KernelConstants& c) {
  const double* __restrict dx = b.dx.data();
  const double* __restrict dy = b.dy.data();
  const double* __restrict dz = b.dz.data();
  const double* __restrict rad_i = b.ri.data();
  const double* __restrict rad_j = b.rj.data();
  double* __restrict terms = b.terms.data();
  std::size_t vdw_pairs = 0;
#pragma omp simd reduction(+ : vdw_pairs)
  for (std::size_t q = 0; q < count; ++q) {
    const double ri = rad_i[q], rj = rad_j[q];
    const double touch = ri + rj;
    const double r = std::sqrt(dx[q] * dx[q] + dy[q] * dy[q] + dz[q] * dz[q]);
    // contact_kernel's merged division with |xi_old|^2 taken as 1 (no
    // history): 1 / (r (R_i + R_j)), times R_i + R_j.
    const double inv_all = 1.0 / (r * touch);
    const double inv_r = touch * inv_all;
    const double overlap = touch - r;
    const bool in_vdw = overlap > -c.reach;
    const double f_normal = 0.0 - (in_vdw ? hamaker_force(overlap, ri, rj, touch, c) : 0.0);
    terms[8 * q + 0] = f_normal * (dx[q] * inv_r);
    terms[8 * q + 1] = f_normal * (dy[q] * inv_r);
    terms[8 * q + 2] = f_normal * (dz[q] * inv_r);
    for (int z = 3; z < 8; ++z) terms[8 * q + z] = 0.0;
    vdw_pairs += in_vdw ? 1 : 0;
  }
  return vdw_pairs;
}

}  // namespace finepack
