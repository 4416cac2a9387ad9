// Measures inside a region of the box (docs/PHYSICS.md section 8, "In a
// region"): a container's contents, a spread layer. The region is an
// axis-aligned box or a vertical cylinder with a height range.
//
// Porosity: one minus the spheres' volume inside the region over its
// volume, each sphere cut at the region's faces (and at the periodic
// images of the box). A sphere wholly inside counts whole; one cut only by
// the horizontal faces exactly (sphere_slab.hpp); one cut by a side is
// integrated over its height: the area of its horizontal slice inside the
// region's cross-section in closed form (a disk and a rectangle, or two
// disks), the integral by Gauss-Legendre quadrature over the sphere's
// polar angle, in pieces between the kinks where the slice's rim meets a
// side, to some 1e-9 of the sphere's volume.
//
// The spheres whose centres lie in the region: their count, mean
// coordination (analysis/coordination.hpp's rule) and size quantiles by
// number.
#pragma once

#include <cstddef>
#include <vector>

#include "boundary/domain.hpp"
#include "boundary/region.hpp"
#include "core/vec3.hpp"
#include "state/particles.hpp"

namespace finepack {

struct RegionMeasures {
  double volume = 0;        // m^3
  double solid_volume = 0;  // m^3, the spheres' inside it
  double porosity = 0;
  std::size_t centres = 0;           // spheres whose centres lie inside
  double coordination = 0;           // their mean coordination number (NaN: none)
  double d10 = 0, d50 = 0, d90 = 0;  // m, their diameters' quantiles by number (NaN: none)
};

// The volume of the sphere (centre c, radius r) inside the region, its
// periodic images in a box lx x ly included.
[[nodiscard]] double sphere_volume_in(const Region& region, const Vec3& c, double r, double lx,
                                      double ly);

// `coordination`: each sphere's coordination number (coordination_numbers).
[[nodiscard]] RegionMeasures measure_region(const Particles& particles, const Domain& domain,
                                            const Region& region,
                                            const std::vector<int>& coordination);

}  // namespace finepack
