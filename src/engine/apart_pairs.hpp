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
// Here they are split off in the finder's first pass (apart_finder.hpp)
// and get a kernel of their own, with the full kernel's arithmetic for what they need, so the
// same bits: the pair evaluator's frame (with no history) and the cohesion
// part's attraction. The full kernel's terms for such a pair
// differ from these only in zeros' signs (its tangential force is +-0), and
// adding +-0 to a particle's sums, which start at +0, changes no bit.
//
// The sums must still take every pair in falling entry order (the order
// that makes results independent of threads), so the split records, per
// pair in entry order, which of the two term arrays holds its record.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "engine/contact_kernel.hpp"
#include "model/pair_evaluator.hpp"

namespace finepack {

struct ApartPairs {
  // In, per apart pair: separation x_i - x_j (minimum image) and radii.
  std::span<double> dx, dy, dz, ri, rj;
  // Out, per apart pair: its terms record as pair_terms() writes it
  // (pair_terms.hpp): the force on i, then zeros (no torque arm, |Fn| = 0),
  // and the same on j.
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

// The cohesion part's force on apart pairs (count a multiple of
// kKernelPad: see pad()) into their terms records; returns how many are
// inside its range (the kernel's vdw_pairs). The pair evaluator's frame and
// attraction, as contact_kernel computes them for a pair that does not
// touch and has no history.
template <class Model, class Consts>
inline std::size_t apart_kernel(ApartPairs& b, std::size_t count, const Consts& constants) {
  using Eval = model::PairEvaluator<Model>;
  const Consts consts = constants;
  const double* __restrict dx = b.dx.data();
  const double* __restrict dy = b.dy.data();
  const double* __restrict dz = b.dz.data();
  const double* __restrict rad_i = b.ri.data();
  const double* __restrict rad_j = b.rj.data();
  double* __restrict terms = b.terms.data();
  std::size_t attracting = 0;
#pragma omp simd reduction(+ : attracting)
  for (std::size_t q = 0; q < count; ++q) {
    const auto& c = consts.at(q);
    const double ri = rad_i[q], rj = rad_j[q];
    const model::Frame<double> f = Eval::frame(c, Vec3{dx[q], dy[q], dz[q]}, ri, rj, 0.0, false);
    const laws::Attraction<double> pull = Model::Cohesion::pair(c.cohesion, ri, rj, -f.overlap);
    const double f_normal = 0.0 - pull.force;
    double* const record = terms + kTermDoubles * q;
    record[0] = f_normal * f.n.x;
    record[1] = f_normal * f.n.y;
    record[2] = f_normal * f.n.z;
    for (int z = 3; z < 8; ++z) record[z] = 0.0;
    for (int z = 0; z < 3; ++z) record[8 + z] = -record[z];  // on j
    for (int z = 11; z < 16; ++z) record[z] = 0.0;
    attracting += pull.in_range ? 1 : 0;
  }
  return attracting;
}

}  // namespace finepack
