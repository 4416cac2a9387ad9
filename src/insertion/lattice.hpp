// The paper's initial state (docs/PHYSICS.md section 7): spheres on an
// nx x ny x nz simple-cubic lattice whose cell is slightly larger than the
// largest diameter, so nothing overlaps, in a box periodic in x and y above a
// floor at z = 0. Sizes are assigned to sites at random and a small seeded
// jitter breaks the lattice symmetry [choice].
#pragma once

#include <cstdint>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

struct LatticeSpec {
  int nx = 15;  // sites along x (periodic); the paper: 15 x 15 x 20 = 4500
  int ny = 15;  // sites along y (periodic)
  int nz = 20;  // layers along z
  // Cell length a = cell_factor * (largest diameter in the list); > 1 so that
  // neighbouring spheres start apart.
  double cell_factor = 1.1;
  // m/s: each velocity component uniform in [-j, j]. A tiny random velocity
  // lets an otherwise perfect lattice fall asymmetrically.
  double velocity_jitter = 0.01;
  // Fraction, in [0, 1], of each sphere's free gap (a - d_i) / 2: each centre
  // coordinate moves by a uniform amount within +-fraction * gap, so a sphere
  // never leaves its cell and spheres never overlap.
  double position_jitter = 0.0;
  // m: gap added below the bottom layer; centres at z = (k + 0.5) a + z_offset.
  double z_offset = 0.0;
  std::uint64_t seed = 12345;
};

struct InsertionResult {
  Particles particles;       // in site order: x fastest, then y, then z
  Domain domain;             // lx = nx a, ly = ny a, floor at z = 0
  double cell_length = 0.0;  // m, a
};

// Throws std::invalid_argument for non-positive counts, cell_factor <= 1,
// negative or non-finite jitters, position_jitter > 1, negative z_offset.
void validate(const LatticeSpec& spec);

// Number of lattice sites, nx * ny * nz.
std::size_t site_count(const LatticeSpec& spec);

// Places one sphere of each diameter (m) on the lattice, sphere k of
// material materials[k] with that material's density densities[m] (kg/m^3).
// diameters.size() must equal site_count(spec). The list is shuffled with a
// seeded Fisher-Yates shuffle before site i takes entry i, so the result
// depends only on the spec (seed included) and the list.
InsertionResult insert_lattice(const LatticeSpec& spec, const std::vector<double>& diameters,
                               const std::vector<std::uint16_t>& materials,
                               const std::vector<double>& densities);
// Every sphere of one material of density `density`.
InsertionResult insert_lattice(const LatticeSpec& spec, const std::vector<double>& diameters,
                               double density);

}  // namespace finepack
