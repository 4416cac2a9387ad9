// A region of the box: an axis-aligned box or a vertical cylinder with a
// height range. The measurements in a region (analysis/region.hpp) and the
// pour's insertion region (insertion/pour.hpp) are both one.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/vec3.hpp"

namespace finepack {

struct Region {
  enum class Kind { kBox, kCylinder } kind = Kind::kBox;
  Vec3 lo, hi;                        // m, a box's corners; a cylinder's height range in lo.z, hi.z
  double cx = 0, cy = 0, radius = 0;  // m, a cylinder's axis and radius

  [[nodiscard]] double volume() const {
    const double h = hi.z - lo.z;
    if (kind == Kind::kCylinder) return std::numbers::pi * radius * radius * h;
    return (hi.x - lo.x) * (hi.y - lo.y) * h;
  }
  [[nodiscard]] bool contains(const Vec3& x) const {
    if (x.z < lo.z || x.z > hi.z) return false;
    if (kind == Kind::kCylinder) return std::hypot(x.x - cx, x.y - cy) <= radius;
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y;
  }
  // The region's bounding box, lo and hi.
  [[nodiscard]] std::pair<Vec3, Vec3> bounds() const {
    if (kind == Kind::kBox) return {lo, hi};
    return {{cx - radius, cy - radius, lo.z}, {cx + radius, cy + radius, hi.z}};
  }
};

// The region a case's keys give: `box` = [x0, y0, z0, x1, y1, z1] or
// `cylinder` = [x, y, radius, z0, z1] (m; the one that is set), if any.
inline std::optional<Region> region_from(const std::vector<double>& box,
                                         const std::vector<double>& cylinder) {
  Region g;
  if (box.size() == 6) {
    g.lo = {box[0], box[1], box[2]};
    g.hi = {box[3], box[4], box[5]};
    return g;
  }
  if (cylinder.size() == 5) {
    g.kind = Region::Kind::kCylinder;
    g.cx = cylinder[0], g.cy = cylinder[1], g.radius = cylinder[2];
    g.lo.z = cylinder[3], g.hi.z = cylinder[4];
    return g;
  }
  return std::nullopt;
}

}  // namespace finepack
