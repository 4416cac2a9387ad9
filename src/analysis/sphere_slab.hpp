// Exact volume of the part of a sphere that lies in a horizontal slab, for
// the bulk porosity (docs/PHYSICS.md section 8). Slicing the sphere of radius R at
// height t above its centre gives a disc of area pi (R^2 - t^2), so the part
// between t = u and t = v (clipped to [-R, R]) has the volume
//   V = pi [R^2 t - t^3 / 3]_u^v,
// which covers the spherical cap (one cut) and the segment (two cuts). For a
// cap of height h, u = R - h and v = R give the textbook pi h^2 (3R - h) / 3.
#pragma once

#include <algorithm>
#include <numbers>

namespace finepack {

// Volume of the sphere (centre height zc, radius R) inside z_lo <= z <= z_hi;
// 0 when they do not meet.
[[nodiscard]] inline double sphere_slab_volume(double radius, double zc, double z_lo, double z_hi) {
  const double u = std::max(z_lo - zc, -radius);
  const double v = std::min(z_hi - zc, radius);
  if (!(v > u)) return 0.0;
  const auto primitive = [radius](double t) { return radius * radius * t - t * t * t / 3.0; };
  return std::numbers::pi * (primitive(v) - primitive(u));
}

}  // namespace finepack
