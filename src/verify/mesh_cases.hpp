// Flat squares cut into triangles in several ways, for the checks that a
// mesh wall's contacts do not depend on the triangulation (the mesh_walls
// family and the tests).
#pragma once

#include <vector>

#include "boundary/triangle_mesh.hpp"

namespace finepack::verify {

// The square [0, L]^2 at height z, n x n squares of two triangles each
// (their normals up).
inline std::vector<Triangle> grid_square(double L, int n, double z) {
  std::vector<Triangle> out;
  const auto at = [&](int i, int j) { return Vec3{L * i / n, L * j / n, z}; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return out;
}

// The same square cut into long thin triangles: a fan from the corner
// (0, 0) to `cuts` points along each of the two far sides.
inline std::vector<Triangle> fan_square(double L, int cuts, double z) {
  std::vector<Vec3> rim;
  for (int k = 0; k <= cuts; ++k) rim.push_back({L, L * k / cuts, z});
  for (int k = cuts - 1; k >= 0; --k) rim.push_back({L * k / cuts, L, z});
  std::vector<Triangle> out;
  for (std::size_t k = 0; k + 1 < rim.size(); ++k)
    out.push_back({Vec3{0, 0, z}, rim[k], rim[k + 1]});
  return out;
}

// Each corner moved by f (a turn, a shift).
template <class F>
std::vector<Triangle> moved(std::vector<Triangle> tris, F&& f) {
  for (Triangle& t : tris)
    for (Vec3& v : t) v = f(v);
  return tris;
}

}  // namespace finepack::verify
