// The simulation box: periodic in x and y with lengths lx, ly and the origin
// at 0; open in z above an optional flat floor at z = 0 and an optional
// outlet below which spheres leave (docs/PHYSICS.md section 7).
#pragma once

#include <cmath>
#include <limits>

#include "core/vec3.hpp"

namespace finepack {

struct Domain {
  double lx = 0.0;  // m, periodic length in x
  double ly = 0.0;  // m, periodic length in y
  bool floor = true;
  // m: a sphere whose centre falls below it leaves the run (an open
  // bottom: a hopper's discharge); -inf: none.
  double outlet_z = -std::numeric_limits<double>::infinity();

  [[nodiscard]] bool has_outlet() const { return std::isfinite(outlet_z); }
  [[nodiscard]] bool leaves(const Vec3& x) const { return x.z < outlet_z; }

  // Minimum-image form of a separation vector across the periodic faces.
  [[nodiscard]] Vec3 minimum_image(Vec3 d) const {
    d.x = nearest_image(d.x, lx);
    d.y = nearest_image(d.y, ly);
    return d;
  }

  // Positions in the engine lie in the box, so |d| < L and one shift
  // suffices: branches instead of nearbyint(d / L), a library call on
  // baseline x86-64 and once the costliest line of the pair loop. Anything
  // farther (analysis of unwrapped input) takes the general path.
  static double nearest_image(double d, double l) {
    const double h = 0.5 * l;
    if (d > h)
      d -= l;
    else if (d < -h)
      d += l;
    if (d > h || d < -h) d -= l * std::nearbyint(d / l);
    return d;
  }

  // nearest_image for separations of positions inside the box (|d| < L)
  // with two selects and no branch: equal, bit for bit, to nearest_image on
  // such separations. The hot loops over pairs use it.
  static double nearest_image_in_box(double d, double l) {
    const double h = 0.5 * l;
    d = d > h ? d - l : d;
    d = d < -h ? d + l : d;
    return d;
  }

  // Maps a position back into [0, lx) x [0, ly).
  void wrap(Vec3& p) const {
    if (p.x < 0.0 || p.x >= lx) p.x -= lx * std::floor(p.x / lx);
    if (p.y < 0.0 || p.y >= ly) p.y -= ly * std::floor(p.y / ly);
    if (p.x >= lx) p.x -= lx;  // guards the rounding of tiny negatives
    if (p.y >= ly) p.y -= ly;
  }

  [[nodiscard]] double area() const { return lx * ly; }
};

}  // namespace finepack
