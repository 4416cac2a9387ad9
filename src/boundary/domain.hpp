// The simulation box: x in [0, lx) and y in [0, ly), each side periodic or
// open (a sphere that crosses an open side leaves the run); open in z above
// an optional flat floor at z = 0 and an optional outlet below which spheres
// leave (docs/PHYSICS.md section 7).
#pragma once

#include <cmath>
#include <limits>

#include "core/vec3.hpp"

namespace finepack {

struct Domain {
  double lx = 0.0;  // m, the box's length in x
  double ly = 0.0;  // m, the box's length in y
  bool floor = true;
  // m: a sphere whose centre falls below it leaves the run (an open
  // bottom: a hopper's discharge); -inf: none.
  double outlet_z = -std::numeric_limits<double>::infinity();
  bool periodic_x = true;  // false: open in x, a sphere beyond 0 or lx leaves
  bool periodic_y = true;

  [[nodiscard]] bool has_outlet() const { return std::isfinite(outlet_z); }
  // Whether spheres can leave the run: by the outlet or an open side.
  [[nodiscard]] bool has_exits() const { return has_outlet() || !periodic_x || !periodic_y; }
  [[nodiscard]] bool leaves(const Vec3& x) const {
    return x.z < outlet_z || (!periodic_x && (x.x < 0.0 || x.x >= lx)) ||
           (!periodic_y && (x.y < 0.0 || x.y >= ly));
  }

  // The period of the images in x and y: the box's length on a periodic
  // side, infinite on an open one. Every minimum image and wrap takes these,
  // so an open side needs no branch in the loops: with an infinite period
  // the images' selects and the wrap keep the coordinate as it is.
  [[nodiscard]] double period_x() const { return periodic_x ? lx : kNoPeriod; }
  [[nodiscard]] double period_y() const { return periodic_y ? ly : kNoPeriod; }
  static constexpr double kNoPeriod = std::numeric_limits<double>::infinity();

  // Minimum-image form of a separation vector across the periodic faces.
  [[nodiscard]] Vec3 minimum_image(Vec3 d) const {
    d.x = nearest_image(d.x, period_x());
    d.y = nearest_image(d.y, period_y());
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

  // Maps a position back into [0, lx) x [0, ly) across the periodic sides;
  // on an open side it stays where it is (beyond the box, it leaves the run
  // at the next rebuild).
  void wrap(Vec3& p) const {
    if (periodic_x) wrap_one(p.x, lx);
    if (periodic_y) wrap_one(p.y, ly);
  }
  static void wrap_one(double& u, double l) {
    if (u < 0.0 || u >= l) u -= l * std::floor(u / l);
    if (u >= l) u -= l;  // guards the rounding of tiny negatives
  }

  [[nodiscard]] double area() const { return lx * ly; }
};

}  // namespace finepack
