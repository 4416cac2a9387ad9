// Porosity of a packing (docs/PHYSICS.md section 8).
//
// Box porosity, the paper's measure: void over the volume of the box that
// just covers the packing, area lx * ly times the height of the highest
// particle top, h_top = max(z_i + R_i), measured from the floor (z = 0).
//
// Bulk porosity, our [choice]: the same ratio in a slab z_lo <= z <= z_hi
// away from the floor and from the rough top, where the box porosity is
// biased by the ordering against the wall and by the voids between the top
// particles. Sphere volumes are cut exactly at the slab faces
// (sphere_slab.hpp), so a slab inside a crystal gives its exact value.
//
// Porosity below the surface, our [choice] too: the same ratio between the
// base and the surface height h_s, the mean of the columns' tops. The box
// is cut into square columns about one mean diameter wide; a column's top
// is the highest particle top, z_i + R_i, among the spheres whose centres
// lie in it (the base for an empty column). A shallow bed's box porosity
// is mostly its rough top; below h_s that top's voids count only where
// they reach below the mean.
#pragma once

#include <cstddef>
#include <vector>

#include "boundary/domain.hpp"
#include "state/particles.hpp"

namespace finepack {

struct Porosity {
  double box = 0.0;         // the paper's porosity; NaN for an empty packing
  double base = 0.0;        // m, bottom of the box: the floor z = 0 (lowest bottom without floor)
  double h_top = 0.0;       // m, max(z_i + R_i)
  double bulk = 0.0;        // porosity in [slab_lo, slab_hi]; NaN when !bulk_valid
  double slab_lo = 0.0;     // m
  double slab_hi = 0.0;     // m
  bool bulk_valid = false;  // false when the slab is thinner than a mean diameter (a bed too
                            // thin for the margins)
  double h_surface = 0.0;   // m, the mean of the columns' tops
  double below_surface = 0.0;  // porosity in [base, h_surface]
  double depth = 0.0;          // (h_surface - base) over the smallest diameter
};

inline constexpr double kBulkMarginDiameters = 3.0;  // [choice], docs/PHYSICS.md section 8

// Both porosities; the slab is [base + margin, h_top - margin] with
// margin = margin_diameters * (mean diameter).
[[nodiscard]] Porosity porosity(const Particles& particles, const Domain& domain,
                                double margin_diameters = kBulkMarginDiameters);

// Porosity inside an explicit slab [z_lo, z_hi]; NaN when z_hi <= z_lo.
[[nodiscard]] double slab_porosity(const Particles& particles, const Domain& domain, double z_lo,
                                   double z_hi);

// Per material (Particles::material, `materials` of them), the share of the
// slab [z_lo, z_hi] its spheres fill (sphere volumes cut at the faces):
// the materials' solid fractions, which add up to 1 - porosity. NaN when
// z_hi <= z_lo.
[[nodiscard]] std::vector<double> slab_solid_fractions(const Particles& particles,
                                                       const Domain& domain, double z_lo,
                                                       double z_hi, std::size_t materials);

}  // namespace finepack
