#include "output/wall_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "files/atomic_file.hpp"

namespace finepack {
namespace {

struct Mesh {
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::size_t> wall;  // per polygon
};

// A square of side `side` about `centre` in the plane of unit normal n.
void add_square(Mesh& m, const Vec3& centre, const Vec3& n, double side, std::size_t wall) {
  const Vec3 u = any_normal(n), v = cross(n, u);
  const std::size_t first = m.points.size();
  for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
    m.points.push_back(centre + (0.5 * side) * (a * u + b * v));
  m.polygons.push_back({first, first + 1, first + 2, first + 3});
  m.wall.push_back(wall);
}

// A disk: one polygon of 48 sides.
void add_disk(Mesh& m, const PlacedWall& w, std::size_t wall) {
  constexpr std::size_t kSides = 48;
  const Vec3 u = any_normal(w.axis), v = cross(w.axis, u);
  std::vector<std::size_t> poly;
  for (std::size_t k = 0; k < kSides; ++k) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / kSides;
    poly.push_back(m.points.size());
    m.points.push_back(w.origin + w.radius * (std::cos(phi) * u + std::sin(phi) * v));
  }
  m.polygons.push_back(poly);
  m.wall.push_back(wall);
}

// The facets of a segment's surface of revolution (a cylinder, a cone).
void add_revolution(Mesh& m, const PlacedWall& w, std::size_t wall) {
  constexpr std::size_t kFacets = 48;
  const Vec3 u = any_normal(w.axis), v = cross(w.axis, u);
  const std::size_t first = m.points.size();
  for (std::size_t k = 0; k < kFacets; ++k) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / kFacets;
    const Vec3 e = std::cos(phi) * u + std::sin(phi) * v;
    m.points.push_back(w.origin + w.radius * e);
    m.points.push_back(w.origin + w.length * w.axis + w.end_radius * e);
  }
  for (std::size_t k = 0; k < kFacets; ++k) {
    const std::size_t a = first + 2 * k, b = first + 2 * ((k + 1) % kFacets);
    m.polygons.push_back({a, b, b + 1, a + 1});
    m.wall.push_back(wall);
  }
}

// A mesh's triangles where they are now.
void add_triangles(Mesh& m, const PlacedWall& w, std::size_t wall) {
  const std::size_t first = m.points.size();
  for (const Vec3& v : w.mesh->vertices()) m.points.push_back(mesh_moved(w, v));
  for (std::size_t t = 0; t < w.mesh->triangles(); ++t) {
    const auto c = w.mesh->corners(t);
    m.polygons.push_back({first + c[0], first + c[1], first + c[2]});
    m.wall.push_back(wall);
  }
}

}  // namespace

void write_walls_vtp(const std::filesystem::path& file, const std::vector<Wall>& walls,
                     const Domain& domain, double time) {
  Mesh m;
  const Vec3 box_centre{0.5 * domain.lx, 0.5 * domain.ly, 0.0};
  const double side = std::max(domain.lx, domain.ly);
  if (domain.floor) add_square(m, box_centre, {0.0, 0.0, 1.0}, side, 0);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const PlacedWall p = place(walls[w], time);
    if (p.mesh) {
      add_triangles(m, p, w + 1);
    } else if (p.shape == WallShape::kPlane && p.half_u > 0.0) {
      const std::size_t first = m.points.size();
      for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
        m.points.push_back(p.origin + (a * p.half_u) * p.side_u + (b * p.half_v) * p.side_v);
      m.polygons.push_back({first, first + 1, first + 2, first + 3});
      m.wall.push_back(w + 1);
    } else if (p.shape == WallShape::kPlane && p.radius > 0.0) {
      add_disk(m, p, w + 1);
    } else if (p.shape == WallShape::kPlane) {
      // The point of the plane nearest the box's centre at the wall's height.
      const Vec3 c{box_centre.x, box_centre.y, p.origin.z};
      add_square(m, c - dot(c - p.origin, p.axis) * p.axis, p.axis, side, w + 1);
    } else {
      add_revolution(m, p, w + 1);
    }
  }
  std::string x = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n  <PolyData>\n    <Piece NumberOfPoints=\"{}\" "
      "NumberOfPolys=\"{}\">\n      <Points>\n        <DataArray type=\"Float64\" "
      "NumberOfComponents=\"3\" format=\"ascii\">\n",
      m.points.size(), m.polygons.size());
  for (const Vec3& p : m.points) x += fmt::format("{} {} {}\n", p.x, p.y, p.z);
  x += "        </DataArray>\n      </Points>\n      <Polys>\n        <DataArray "
       "type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t end = 0;
  std::string offsets;
  for (const auto& poly : m.polygons) {
    for (const std::size_t k : poly) x += fmt::format("{} ", k);
    x += "\n";
    end += poly.size();
    offsets += fmt::format("{}\n", end);
  }
  x += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
       "format=\"ascii\">\n" +
       offsets +
       "        </DataArray>\n      </Polys>\n      <CellData>\n        <DataArray "
       "type=\"Int32\" Name=\"wall\" format=\"ascii\">\n";
  for (const std::size_t w : m.wall) x += fmt::format("{}\n", w);
  x += "        </DataArray>\n      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomically(file, x);
}

}  // namespace finepack
