// Radial distribution function of a packing (docs/PHYSICS.md section 8):
//   g(r) = dN(r) / (4 pi r^2 dr rho_N),
// distances in units of a length chosen by the caller: the diameter of a
// monosized packing, the smallest radius of a bimodal or Gaussian one (so the
// 50:100 um peaks fall at 2, 3 and 4).
//
// Finite-height correction. The packing is periodic in x and y but bounded in
// z by the floor and the free surface, so a shell around a particle near
// either end lies partly outside the packing and would lower g there. We take
// the slab of centres [zc_min, zc_max], rho_N = N / (lx ly (zc_max - zc_min)),
// and count for particle i at height z0 only the part of the shell inside the
// slab. By Archimedes' hat-box theorem the area of a sphere between two
// horizontal planes is proportional to their distance, so that part is
//   f_i(r) = (min(z0 + r, zc_max) - max(z0 - r, zc_min)) / (2r), in [0, 1],
// and g(r_k) = (ordered pairs in bin k) / (rho_N * V_k * sum_i f_i(r_k)), with
// f at the bin centre and V_k the exact shell volume 4 pi/3 (r_hi^3 - r_lo^3)
// (4 pi r^2 dr to first order; exact keeps the first bins unbiased).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

struct Rdf {
  double length_unit = 0.0;         // m
  double bin_width = 0.0;           // m
  double rho_n = 0.0;               // 1/m^3, number density in the slab of centres
  double zc_min = 0.0;              // m, lowest centre
  double zc_max = 0.0;              // m, highest centre
  bool valid = false;               // false (g all NaN) for N < 2 or centres all at one height
  std::vector<double> r;            // m, bin centres
  std::vector<double> r_over_unit;  // r / length_unit
  std::vector<double> g;
  std::vector<std::size_t> pairs;  // ordered pairs (both i-j and j-i) counted per bin
};

// The diameter when all radii agree to 1e-12 relative, else the smallest
// radius (docs/PHYSICS.md section 8). Throws std::invalid_argument when empty.
[[nodiscard]] double rdf_length_unit(const Particles& particles);

// The largest RDF distance the periodic box allows, in units of
// `length_unit`: just under half its shorter side (one image per pair).
[[nodiscard]] inline double rdf_largest_range(const Domain& domain, double length_unit) {
  return 0.499 * std::min(domain.lx, domain.ly) / length_unit;
}

// g(r) on bins of width bin_width_units * length_unit up to
// r_max_units * length_unit (rounded up to whole bins, or down where up would
// pass half the periodic box). O(N) pair search
// through a cell grid of cell side >= r_max, plus O(N * bins) for the
// correction. Throws std::invalid_argument for non-positive arguments or an
// r_max beyond half the periodic box.
[[nodiscard]] Rdf radial_distribution(const Particles& particles, const Domain& domain,
                                      double length_unit, double r_max_units,
                                      double bin_width_units);

}  // namespace finepack
