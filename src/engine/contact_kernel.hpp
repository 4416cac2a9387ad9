// The branch-free sphere-sphere kernel of the stepping path: MODEL.md
// sections 2-4 (Hertz with damping and the clamp, Mindlin-Deresiewicz with
// the history rotated into the tangent plane, Hamaker) for a packed block of
// pairs in range, one pair per SIMD lane.
//
// Everything a pair needs is copied first into contiguous arrays
// (PackedPairs), so every load is unit-stride and the loops vectorise
// without gathers; ifs are selects, and divisions are merged (one for 1/r
// and 1/(R_i + R_j), one for 1/|xi| and 1/xi_max). The per-pair reference is
// ForceField::compute; the two agree to rounding (tests/test_force_pipeline.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <vector>

#include "engine/pair_terms.hpp"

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
// load of another's pending store (4K aliasing) and wait: the kernel alone
// took 13.1 ns per pair at 512 pairs against 8.7 ns at 520 (separately
// allocated arrays 4112 B apart).
inline std::size_t block_capacity(std::size_t pairs) {
  return (pairs + 499) / 512 * 512 + 12;  // the least 512 m + 12 >= pairs
}
inline void lay_out_block_arrays(std::vector<double>& storage, std::span<std::span<double>* const> arrays,
                                 std::span<double>& terms, std::size_t capacity) {
  storage.assign((arrays.size() + kTermDoubles) * capacity + 7, 0.0);
  double* const start = storage.data() + (64 - reinterpret_cast<std::uintptr_t>(storage.data()) % 64) % 64 / 8;
  for (std::size_t k = 0; k < arrays.size(); ++k) *arrays[k] = {start + k * capacity, capacity};
  terms = {start + arrays.size() * capacity, kTermDoubles * capacity};
}

struct PackedPairs {
  // Views of one buffer (reserve_for), each `capacity` doubles long.
  // In: separation x_i - x_j (minimum image), radii, v_i - v_j,
  // R_i w_i + R_j w_j, and the stored tangential displacement.
  std::span<double> dx, dy, dz, ri, rj, dvx, dvy, dvz, cwx, cwy, cwz, sx, sy, sz;
  // Out: force on i, torque arm (torque on i is R_i arm, on j R_j arm), |Fn|,
  // new tangential displacement, touching flag.
  std::span<double> fx, fy, fz, ax, ay, az, fn, ex, ey, ez;
  // Passed between the kernel's loops: the unit normal, xi_max, the normal
  // force with vdW, r, the merged reciprocal, R_eff, 1 - |xi| / xi_max,
  // 1 / |xi| after the cap and the cap's factor on the displacement (applied
  // in the last loop: written back over its input in the cap's loop, GCC
  // made the scaled displacement a masked store behind a branch on whether
  // any lane was capped, a third slower in vectors with pairs out of
  // contact; in arrays of its own it cost all pairs 1 ns more).
  std::span<double> nx, ny, nz, xi_max, f_normal, r, inv_all, r_eff, slack, inv_len, cap_scale;
  // After the kernel, per pair kTermDoubles: its outputs as pair_terms()
  // records (pair_terms.hpp), for the sums.
  std::span<double> terms;
  // 1 for touching, else 0; 8 bytes wide like the doubles, so the loop
  // vectorises 4 pairs at a time (a byte output made GCC take 32 pairs per
  // iteration, spilling most of its registers to the stack: 4% of a step).
  std::span<std::uint64_t> touching;
  // The list entry each packed pair came from (its row and partner are the
  // list's: not packed, one output stream fewer for find_and_pack, whose
  // output pointers already outnumber the registers).
  std::span<std::uint32_t> entry;

  PackedPairs() = default;
  PackedPairs(PackedPairs&&) = default;  // the views stay on the moved buffer
  PackedPairs& operator=(PackedPairs&&) = default;
  PackedPairs(const PackedPairs&) = delete;
  PackedPairs& operator=(const PackedPairs&) = delete;

  void reserve_for(std::size_t pairs) {
    if (capacity_ >= pairs) return;
    capacity_ = block_capacity(pairs);
    std::span<double>* const arrays[] = {&dx, &dy, &dz, &ri, &rj, &dvx, &dvy, &dvz, &cwx, &cwy, &cwz, &sx, &sy,
                                         &sz, &fx, &fy, &fz, &ax, &ay, &az, &fn, &ex, &ey, &ez, &nx, &ny,
                                         &nz, &xi_max, &f_normal, &r, &inv_all, &r_eff, &slack, &inv_len,
                                         &cap_scale};
    lay_out_block_arrays(storage_, arrays, terms, capacity_);
    touching_storage_.assign(capacity_, 0);
    touching = touching_storage_;
    entry_storage_.assign(capacity_, 0);
    entry = entry_storage_;
  }

  // Fills the slots from `pairs` up to the next multiple of kKernelPad with
  // unit spheres 10 m apart: finite through the kernel, not touching, not in
  // any vdW range, so they add nothing to the counts. Returns the padded
  // count; the caller reads back only the first `pairs` results.
  std::size_t pad(std::size_t pairs) {
    const std::size_t padded = (pairs + kKernelPad - 1) / kKernelPad * kKernelPad;
    for (std::size_t a = pairs; a < padded; ++a) {
      dx[a] = 10.0, dy[a] = 0.0, dz[a] = 0.0;
      ri[a] = rj[a] = 1.0;
      dvx[a] = dvy[a] = dvz[a] = cwx[a] = cwy[a] = cwz[a] = sx[a] = sy[a] = sz[a] = 0.0;
    }
    return padded;
  }

 private:
  std::size_t capacity_ = 0;
  std::vector<double> storage_;
  std::vector<std::uint64_t> touching_storage_;
  std::vector<std::uint32_t> entry_storage_;
};

struct KernelConstants {
  double modulus;      // E, or 0 with the normal law off
  double gamma;        // damping time, or 0 with damping off
  double slip;         // xi_max / xi_n
  double mu;           // sliding friction, or 0 with the tangential law off
  bool tangential;     // keep a tangential history
  double dt;           // s
  double reach;        // vdW cut-off beyond touching
  double h_min;        // m
  double hamaker_64_6; // 64 H / 6
};

struct KernelCounts {
  std::size_t contacts = 0, vdw_pairs = 0, clamped = 0, sliding = 0;
  double max_overlap_ratio = 0.0;
};

// Hamaker's sphere-sphere force, eq. 10 (MODEL.md section 4): its
// magnitude (attractive) at the gap max(-overlap, h_min), touch = R_i + R_j.
// Shared by contact_kernel and apart_kernel (apart_pairs.hpp), whose
// results must agree bit for bit.
inline double hamaker_force(double overlap, double ri, double rj, double touch, const KernelConstants& c) {
  const double h = -overlap > c.h_min ? -overlap : c.h_min;
  const double a = h * h + 2.0 * touch * h;
  const double bb = a + 4.0 * ri * rj;
  const double rr = ri * rj;
  return c.hamaker_64_6 * rr * rr * rr * (h + touch) / (a * a * bb * bb);
}

// Largest c (see the kernel) for which the rotation uses its series.
inline constexpr double kTiltSeries = 1e-4;

// Returns the number of pairs whose tilt reached kTiltSeries (always 0 with
// kExactTilt); the caller then runs the block again with kExactTilt, which
// gives those pairs the exact form and the others the same series, and keeps
// only that run's outputs and counts.
template <bool kVdw, bool kExactTilt>
inline std::size_t contact_kernel(PackedPairs& b, std::size_t count, const KernelConstants& c,
                                  KernelCounts& counts) {
  const double* __restrict dx = b.dx.data();
  const double* __restrict dy = b.dy.data();
  const double* __restrict dz = b.dz.data();
  const double* __restrict rad_i = b.ri.data();
  const double* __restrict rad_j = b.rj.data();
  const double* __restrict dvx = b.dvx.data();
  const double* __restrict dvy = b.dvy.data();
  const double* __restrict dvz = b.dvz.data();
  const double* __restrict cwx = b.cwx.data();
  const double* __restrict cwy = b.cwy.data();
  const double* __restrict cwz = b.cwz.data();
  const double* __restrict shx = b.sx.data();
  const double* __restrict shy = b.sy.data();
  const double* __restrict shz = b.sz.data();
  double* __restrict fx = b.fx.data();
  double* __restrict fy = b.fy.data();
  double* __restrict fz = b.fz.data();
  double* __restrict ax = b.ax.data();
  double* __restrict ay = b.ay.data();
  double* __restrict az = b.az.data();
  double* __restrict fn_out = b.fn.data();
  double* __restrict ex_out = b.ex.data();
  double* __restrict ey_out = b.ey.data();
  double* __restrict ez_out = b.ez.data();
  std::uint64_t* __restrict touching_out = b.touching.data();
  double* __restrict n_x = b.nx.data();
  double* __restrict n_y = b.ny.data();
  double* __restrict n_z = b.nz.data();
  double* __restrict xi_max_of = b.xi_max.data();
  double* __restrict f_normal_of = b.f_normal.data();
  double* __restrict r_of = b.r.data();
  double* __restrict inv_all_of = b.inv_all.data();
  double* __restrict r_eff_of = b.r_eff.data();
  double* __restrict slack_of = b.slack.data();
  double* __restrict inv_len_of = b.inv_len.data();
  double* __restrict cap_scale_of = b.cap_scale.data();

  std::size_t contacts = 0, vdw_pairs = 0, clamped = 0, sliding = 0, steep = 0;
  double max_ratio = 0.0;
  const double modulus = c.modulus, gamma = c.gamma, slip = c.slip, mu = c.mu, dt = c.dt;
  const bool tangential = c.tangential;

  // Four loops over the block, each short enough for the core to overlap
  // the long chains (square root, division, square root ...) of several
  // iterations. As one loop of some 250 instructions per 4 pairs, one
  // iteration filled the reorder window and the chains of successive pairs
  // ran one after another: the split made the settled bed 10% faster. What
  // passes from one loop to the next is stored as doubles (PackedPairs' arrays
  // passed between the loops), so the arithmetic, in the same order,
  // gives the same results bit for bit.
#pragma omp simd reduction(+ : contacts) reduction(max : max_ratio)
  for (std::size_t q = 0; q < count; ++q) {  // the normal and the separation
    const double ri = rad_i[q], rj = rad_j[q];
    const double touch = ri + rj;
    const double r = std::sqrt(dx[q] * dx[q] + dy[q] * dy[q] + dz[q] * dz[q]);
    const double sx = shx[q], sy = shy[q], sz = shz[q];
    const double old2 = sx * sx + sy * sy + sz * sz;
    const double old2_safe = old2 > 0.0 ? old2 : 1.0;
    // One division for 1/r, 1/(R_i + R_j) and 1/|xi_old|^2.
    const double inv_all = 1.0 / (r * touch * old2_safe);
    const double inv_r_touch = old2_safe * inv_all;
    const double inv_r = touch * inv_r_touch;
    n_x[q] = dx[q] * inv_r, n_y[q] = dy[q] * inv_r, n_z[q] = dz[q] * inv_r;
    const double overlap = touch - r;
    const bool is_touching = overlap > 0.0;
    const double ov = is_touching ? overlap : 0.0;
    r_eff_of[q] = ri * rj * r * inv_r_touch;  // R_i R_j / (R_i + R_j)
    r_of[q] = r;
    inv_all_of[q] = inv_all;
    touching_out[q] = is_touching ? 1 : 0;
    contacts += is_touching ? 1 : 0;
    const double ratio = ov / (ri < rj ? ri : rj);  // std::min would take addresses
    max_ratio = max_ratio > ratio ? max_ratio : ratio;
  }

#pragma omp simd reduction(+ : vdw_pairs, clamped, steep)
  for (std::size_t q = 0; q < count; ++q) {  // the normal force; the history turned
    const double ri = rad_i[q], rj = rad_j[q];
    const double touch = ri + rj;
    const double r = r_of[q], inv_all = inv_all_of[q];
    const double nx = n_x[q], ny = n_y[q], nz = n_z[q];
    const double sx = shx[q], sy = shy[q], sz = shz[q];
    const double old2 = sx * sx + sy * sy + sz * sz;
    const double overlap = touch - r;
    const bool is_touching = overlap > 0.0;
    const double ov = is_touching ? overlap : 0.0;

    // Contact-point velocity of i relative to j: v_ij - (R_i w_i + R_j w_j) x n.
    const double ux = dvx[q] - (cwy[q] * nz - cwz[q] * ny);
    const double uy = dvy[q] - (cwz[q] * nx - cwx[q] * nz);
    const double uz = dvz[q] - (cwx[q] * ny - cwy[q] * nx);
    const double vn = ux * nx + uy * ny + uz * nz;

    // Hertz with damping, clamped at zero (MODEL.md section 2).
    const double sqrt_r_xi = std::sqrt(r_eff_of[q] * ov);
    const double fn_raw = modulus * sqrt_r_xi * ((2.0 / 3.0) * ov - gamma * vn);
    const double fn = fn_raw > 0.0 ? fn_raw : 0.0;

    // Mindlin-Deresiewicz (MODEL.md section 3): rotate the history into the
    // tangent plane keeping its length, add v_t dt (the cap at xi_max comes in
    // the next loop).
    const double sn = sx * nx + sy * ny + sz * nz;
    const double tx = sx - sn * nx, ty = sy - sn * ny, tz = sz - sn * nz;
    // Length kept: |xi_old| / |t| = (1 - c)^(-1/2) with c = (xi_old . n)^2 / |xi_old|^2,
    // the squared sine of the angle n turned through since the last step
    // (c ~ (v_t dt / R)^2: about 1e-11 in a packing, 1e-7 in a 0.1 m/s
    // impact). Below kTiltSeries the series to c^3 is exact to rounding
    // (error 35/128 c^4 < 3e-17); a block with a steeper tilt is run again
    // with the exact form for those pairs. Which form a pair gets depends on
    // its own c only, never on the other pairs of its block, so results do
    // not depend on how rows are cut into blocks or between threads.
    const double c_tilt = sn * sn * r * touch * inv_all;  // sn^2 / |xi_old|^2
    const double series = 1.0 + c_tilt * (0.5 + c_tilt * (0.375 + c_tilt * 0.3125));
    double keep;
    if constexpr (kExactTilt) {
      const double exact = c_tilt < 1.0 ? 1.0 / std::sqrt(c_tilt < 1.0 ? 1.0 - c_tilt : 1.0) : 0.0;
      keep = old2 > 0.0 ? (c_tilt < kTiltSeries ? series : exact) : 0.0;
    } else {
      keep = old2 > 0.0 ? series : 0.0;
      steep += c_tilt >= kTiltSeries ? 1 : 0;
    }
    ex_out[q] = tx * keep + (ux - vn * nx) * dt;
    ey_out[q] = ty * keep + (uy - vn * ny) * dt;
    ez_out[q] = tz * keep + (uz - vn * nz) * dt;
    xi_max_of[q] = slip * ov;
    fn_out[q] = fn;

    double f_normal = fn;
    if constexpr (kVdw) {  // Hamaker, eq. 10, attractive (MODEL.md section 4)
      const bool in_vdw = overlap > -c.reach;
      f_normal -= in_vdw ? hamaker_force(overlap, ri, rj, touch, c) : 0.0;
      vdw_pairs += in_vdw ? 1 : 0;
    }
    f_normal_of[q] = f_normal;
    clamped += (is_touching & (fn_raw < 0.0)) ? 1 : 0;
  }

#pragma omp simd reduction(+ : sliding)
  for (std::size_t q = 0; q < count; ++q) {  // the cap at xi_max (MODEL.md section 3)
    const double ex = ex_out[q], ey = ey_out[q], ez = ez_out[q];
    const double xi_max = xi_max_of[q];
    const bool keep_history = (touching_out[q] != 0) & tangential;
    const double len2 = ex * ex + ey * ey + ez * ez;
    const double len = std::sqrt(len2);
    // One division for 1/|xi| and 1/xi_max: inv = 1 / (|xi| xi_max).
    const double len_xi_max = len * xi_max;
    const double inv_div = 1.0 / (len_xi_max > 0.0 ? len_xi_max : 1.0);
    const double inv = len_xi_max > 0.0 ? inv_div : 0.0;
    const bool capped = len2 > xi_max * xi_max;
    cap_scale_of[q] = capped ? xi_max * xi_max * inv : 1.0;  // xi_max / |xi|
    slack_of[q] = capped ? 0.0 : 1.0 - len2 * inv;           // 1 - |xi| / xi_max
    inv_len_of[q] = capped ? len * inv : xi_max * inv;  // 1 / |xi| after the cap
    sliding += (keep_history & (len2 >= xi_max * xi_max * (1.0 - 1e-12))) ? 1 : 0;
  }

#pragma omp simd
  for (std::size_t q = 0; q < count; ++q) {  // the tangential force; the pair's outputs
    const double cap_scale = cap_scale_of[q];
    const double ex = ex_out[q] * cap_scale, ey = ey_out[q] * cap_scale, ez = ez_out[q] * cap_scale;
    const double nx = n_x[q], ny = n_y[q], nz = n_z[q];
    const double s = slack_of[q];
    const double mobilised = 1.0 - s * std::sqrt(s);  // eq. 6 without pow
    const double ft_scale = -mu * fn_out[q] * mobilised * inv_len_of[q];
    const double ftx = ex * ft_scale, fty = ey * ft_scale, ftz = ez * ft_scale;
    const bool keep_history = (touching_out[q] != 0) & tangential;
    ex_out[q] = keep_history ? ex : 0.0;
    ey_out[q] = keep_history ? ey : 0.0;
    ez_out[q] = keep_history ? ez : 0.0;

    const double f_normal = f_normal_of[q];
    fx[q] = f_normal * nx + ftx;
    fy[q] = f_normal * ny + fty;
    fz[q] = f_normal * nz + ftz;
    ax[q] = fty * nz - ftz * ny;  // ft x n = (-n) x ft, MODEL.md eq. 12
    ay[q] = ftz * nx - ftx * nz;
    az[q] = ftx * ny - fty * nx;
  }
  counts = {contacts, vdw_pairs, clamped, sliding, max_ratio};
  return steep;
}

}  // namespace finepack
