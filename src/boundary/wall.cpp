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

}  // namespace

Vec3 any_normal(const Vec3& a) {
  const Vec3 c = std::abs(a.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 e = cross(a, c);
  return e / norm(e);
}

Vec3 WallMotion::displacement(double t) const {
  Vec3 d = velocity * t;
  // The schedule's stretches up to t, each its velocity times its length.
  for (std::size_t k = 0; k < schedule.size() && schedule[k].time < t; ++k) {
    const double end = k + 1 < schedule.size() ? std::min(t, schedule[k + 1].time) : t;
    d += schedule[k].velocity * (end - schedule[k].time);
  }
  if (amplitude != 0.0) {
    const double tau = oscillation_time(*this, t);
    d += direction * (amplitude * std::sin(2.0 * std::numbers::pi * frequency * tau));
  }
  return d;
}

Vec3 WallMotion::translation_velocity(double t) const {
  Vec3 v = velocity;
  for (std::size_t k = schedule.size(); k-- > 0;) {
    if (schedule[k].time <= t) {
      v += schedule[k].velocity;
      break;
    }
  }
  if (amplitude != 0.0) {
    const double tau = oscillation_time(*this, t);
    const double w = 2.0 * std::numbers::pi * frequency;
    // At rest between taps the plate does not move.
    if (!(tap_interval > 0.0) || tau > 0.0) v += direction * (amplitude * w * std::cos(w * tau));
  }
  return v;
}

bool WallMotion::moves() const {
  return norm2(velocity) > 0.0 || !schedule.empty() || amplitude != 0.0 || angular_velocity != 0.0;
}

PlacedWall place(const Wall& w, double t) {
  PlacedWall p;
  p.shape = w.shape;
  p.moving = w.motion.moves();
  p.origin = p.moving ? w.point + w.motion.displacement(t) : w.point;
  p.axis = w.axis;
  p.velocity = p.moving ? w.motion.translation_velocity(t) : Vec3{};
  p.length = w.length;
  p.radius = w.radius;
  p.end_radius = w.end_radius;
  p.spin = w.motion.angular_velocity;
  if (w.size[0] > 0.0) {
    p.side_u = w.first_side;
    p.side_v = cross(w.axis, w.first_side);
    p.half_u = 0.5 * w.size[0];
    p.half_v = 0.5 * w.size[1];
  }
  return p;
}

Wall floor_wall() {
  Wall w;
  w.name = "floor";
  return w;
}

}  // namespace finepack
