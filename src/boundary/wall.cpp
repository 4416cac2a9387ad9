#include "boundary/wall.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace finepack {
namespace {

// The time since the current tap began (a continuous oscillation: t).
double oscillation_time(const WallMotion& m, double t) {
  if (!(m.tap_interval > 0.0)) return t;
  const double since = t - m.tap_interval * std::floor(t / m.tap_interval);
  return since < 1.0 / m.frequency ? since : 0.0;
}

// A unit vector normal to the unit vector a.
Vec3 any_normal(const Vec3& a) {
  const Vec3 c = std::abs(a.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 e = cross(a, c);
  return e / norm(e);
}

}  // namespace

Vec3 WallMotion::displacement(double t) const {
  Vec3 d = velocity * t;
  if (amplitude != 0.0) {
    const double tau = oscillation_time(*this, t);
    d += direction * (amplitude * std::sin(2.0 * std::numbers::pi * frequency * tau));
  }
  return d;
}

Vec3 WallMotion::translation_velocity(double t) const {
  Vec3 v = velocity;
  if (amplitude != 0.0) {
    const double tau = oscillation_time(*this, t);
    const double w = 2.0 * std::numbers::pi * frequency;
    // At rest between taps the plate does not move.
    if (!(tap_interval > 0.0) || tau > 0.0) v += direction * (amplitude * w * std::cos(w * tau));
  }
  return v;
}

bool WallMotion::moves() const {
  return norm2(velocity) > 0.0 || amplitude != 0.0 || angular_velocity != 0.0;
}

WallPoint nearest_point(const Wall& w, const Vec3& x, double t) {
  const bool moving = w.motion.moves();
  const Vec3 origin = moving ? w.point + w.motion.displacement(t) : w.point;
  const Vec3 rel = x - origin;
  WallPoint out;
  if (w.shape == WallShape::kPlane) {
    out.normal = w.axis;
    out.distance = dot(rel, w.axis);
    if (moving) {
      const Vec3 arm = rel - out.distance * w.axis;  // from the axis to the nearest point
      out.velocity =
          w.motion.translation_velocity(t) + w.motion.angular_velocity * cross(w.axis, arm);
    }
    return out;
  }
  // The meridian plane through x: s along the axis, rho from it; the
  // segment from (0, radius) to (length, end_radius).
  const double s = dot(rel, w.axis);
  const Vec3 radial = rel - s * w.axis;
  const double rho = norm(radial);
  const Vec3 e = rho > 0.0 ? radial / rho : any_normal(w.axis);
  const double ds = w.length, dr = w.end_radius - w.radius;
  const double u = std::clamp((s * ds + (rho - w.radius) * dr) / (ds * ds + dr * dr), 0.0, 1.0);
  const double qs = u * ds, qr = w.radius + u * dr;
  const double ns = s - qs, nr = rho - qr;
  out.distance = std::sqrt(ns * ns + nr * nr);
  // A centre on the surface itself: the face's normal, outward.
  const double len = std::sqrt(ds * ds + dr * dr);
  out.normal = out.distance > 0.0 ? (ns * w.axis + nr * e) / out.distance
                                  : (-dr / len) * w.axis + (ds / len) * e;
  if (moving) {
    out.velocity =
        w.motion.translation_velocity(t) + w.motion.angular_velocity * qr * cross(w.axis, e);
  }
  return out;
}

Wall floor_wall() {
  Wall w;
  w.name = "floor";
  return w;
}

}  // namespace finepack
