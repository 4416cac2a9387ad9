// A wall ([[walls]] in a case file; docs/PHYSICS.md section 7, "Walls"): a surface
// the spheres meet as the partner of infinite radius and mass, with a
// material of its own, moved by a prescribed motion whose displacement is
// an exact function of time (nothing is integrated, so nothing drifts).
//
// Shapes: an unbounded plane (a point and the unit normal of the spheres'
// side; one-sided, like the floor), and a surface of revolution of a
// straight segment about an axis: a cylinder (equal end radii) or a cone
// (a hopper), of a finite axial length and open at both ends. The
// revolution surface is a shell: a sphere meets it from inside or outside,
// and at an open end it meets the rim, where the force turns continuously
// from the face's normal to the rim's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/vec3.hpp"

namespace finepack {

// The floor and at most seven [[walls]]: each sphere carries a contact
// history per wall.
inline constexpr std::size_t kMaxWalls = 8;

enum class WallShape : std::uint8_t { kPlane, kRevolution };

// A wall's motion: the displacement velocity * t + amplitude * sin(2 pi
// frequency t) * direction (with tap_interval > 0 the sine runs one period
// at the start of each interval, then rests: a tap), and a spin about the
// wall's own axis (a plane's normal, a cylinder's axis) that moves its
// surface but not its shape (a roller, a drum, a turntable).
struct WallMotion {
  Vec3 velocity{};              // m/s
  Vec3 direction{};             // unit, of the oscillation
  double amplitude = 0;         // m
  double frequency = 0;         // Hz
  double tap_interval = 0;      // s; 0: a continuous oscillation
  double angular_velocity = 0;  // rad/s, about the axis (right-handed)

  [[nodiscard]] Vec3 displacement(double t) const;
  [[nodiscard]] Vec3 translation_velocity(double t) const;
  [[nodiscard]] bool moves() const;
};

struct Wall {
  std::string name;
  WallShape shape = WallShape::kPlane;
  Vec3 point{};           // m: a plane's point; the revolution's axis at its first end
  Vec3 axis{0, 0, 1};     // unit: a plane's normal (the spheres' side); the revolution's axis
  double length = 0;      // m, the revolution's axial length
  double radius = 0;      // m, the revolution's radius at `point`
  double end_radius = 0;  // m, at point + length * axis (= radius: a cylinder)
  WallMotion motion;
};

// Where a sphere centre x meets wall w at time t: the unit normal from the
// surface to the centre, the centre's distance from the surface along it
// (a plane's is signed: negative behind it), and the surface's velocity at
// the nearest point.
struct WallPoint {
  Vec3 normal;
  double distance = 0;  // m
  Vec3 velocity;        // m/s
};

[[nodiscard]] WallPoint nearest_point(const Wall& w, const Vec3& x, double t);

// The floor as a wall: the plane z = 0, its normal up.
[[nodiscard]] Wall floor_wall();

}  // namespace finepack
