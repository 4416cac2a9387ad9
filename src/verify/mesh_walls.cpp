// Mesh walls: a sphere's elastic impact on a tilted surface of triangles,
// a sphere sliding and spinning over two triangulations of a plane (long
// thin triangles among them), a sphere thrown into a mesh box's corner
// (three contacts of one mesh), and the Hamaker attraction of a surface of
// triangles; each against its closed form or the analytic wall's run.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "files/stl_file.hpp"
#include "verify/csv_out.hpp"
#include "verify/family.hpp"
#include "verify/impact_case.hpp"
#include "verify/list_case.hpp"
#include "verify/measure.hpp"
#include "verify/mesh_cases.hpp"
#include "verify/theory.hpp"
#include "verify/wall_cases.hpp"

namespace finepack::verify {
namespace {

constexpr double kRadius = 25e-6;   // m
constexpr double kSide = 2e-3;      // m, the periodic box
constexpr double kSquare = 1.6e-3;  // m, the meshes' side

// Tolerances, explained in the doc text below.
constexpr double kDurationTol = 1e-3;
constexpr double kOverlapTol = 1e-3;
constexpr double kRestitutionTol = 2e-4;
constexpr double kSameTrajectory = 1e-12;  // of the radius
constexpr double kFlatForceTol = 1e-12;
constexpr double kTiltedForceTol = 1e-9;

std::string vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

// A [[walls]] entry of the triangles, written beside the case.
std::string mesh_entry(const Context& ctx, const std::string& name,
                       const std::vector<Triangle>& tris) {
  std::filesystem::create_directories(ctx.cases_dir());
  const std::filesystem::path file = std::filesystem::absolute(ctx.cases_dir() / (name + ".stl"));
  write_stl(file, tris);
  return fmt::format("[[walls]]\nname = \"{}\"\ntype = \"mesh\"\nfile = \"{}\"\n", name,
                     file.string());
}

std::string plane_entry(const std::string& name, const Vec3& point, const Vec3& normal) {
  return fmt::format("[[walls]]\nname = \"{}\"\ntype = \"plane\"\npoint = {}\nnormal = {}\n", name,
                     vec(point), vec(normal));
}

// The square grid or fan of side kSquare about the point `centre` of the
// plane of unit normal n (its first side along u).
std::vector<Triangle> square_about(const std::vector<Triangle>& flat, const Vec3& centre,
                                   const Vec3& n, const Vec3& u) {
  const Vec3 v = cross(n, u);
  return moved(flat, [&](const Vec3& p) {
    return centre + (p.x - 0.5 * kSquare) * u + (p.y - 0.5 * kSquare) * v + p.z * n;
  });
}

// Elastic impact along e = (0, 0.6, 0.8) on a grid of 8 x 8 squares
// (the sphere meets it at a corner of the grid) or a fan of thin triangles,
// of normal -e through the box centre.
void impact(const Context& ctx, bool fan, double speed, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  const theory::Collision c = theory::sphere_floor(kRadius, mat.density);
  const double t_c = theory::hertz_duration(mat.contact_modulus(), c, speed);
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  const Vec3 e{0.0, 0.6, 0.8};
  const double lead = 0.5 * t_c * speed;
  const std::string name = fmt::format("mesh_impact_{}_{:g}", fan ? "fan" : "grid", speed);
  ListCase lc = elastic_impact_case(name, kSide, t_c);
  const std::vector<Triangle> flat =
      fan ? fan_square(kSquare, 24, 0.0) : grid_square(kSquare, 8, 0.0);
  lc.section(mesh_entry(ctx, name, square_about(flat, mid, -1.0 * e, {1.0, 0.0, 0.0})));
  lc.add({1, kRadius, mid - (kRadius + lead) * e, speed * e, {}});
  const TracedRun run = run_traced(lc, ctx.cases_dir());
  const ParticleSeries& a = run.trace.particle(1);
  std::vector<double> gap;
  for (const Vec3& x : a.x) gap.push_back(-dot(x - mid, e) - kRadius);
  const ContactWindow w = first_contact(a.t, gap);
  const double xi = theory::hertz_max_overlap(mat.contact_modulus(), c, speed);
  const double restitution = -dot(a.v.back(), e) / speed;
  const double duration = w.found ? w.duration() : NAN;
  const std::string label =
      fmt::format("tilted {} v={:g}", fan ? "fan of thin triangles" : "grid of triangles", speed);
  table.relative(label + ": contact duration", duration, t_c, kDurationTol, "s");
  table.relative(label + ": max overlap", w.max_overlap, xi, kOverlapTol, "m");
  table.absolute(label + ": restitution", restitution, 1.0, kRestitutionTol);
  csv.row({fan ? 1.0 : 0.0, speed, run.dt, duration, t_c, w.max_overlap, xi, restitution});
}

// The largest distance (m) between two runs' positions of sphere 1.
double largest_gap(const TracedRun& a, const TracedRun& b) {
  const ParticleSeries &p = a.trace.particle(1), &q = b.trace.particle(1);
  if (p.size() != q.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) worst = std::max(worst, norm(p.x[k] - q.x[k]));
  return worst;
}

// A sphere under gravity on the plane z = 1 mm, sent along a line across
// the triangles' edges and corners, spinning: its trajectory on a grid
// and on a fan of thin triangles against the plane wall's.
void slide(const Context& ctx, CheckTable& table, CsvOut& csv) {
  const double z = 1e-3;
  const auto with = [&](const std::string& name, const std::string& wall) {
    ListCase lc = one_sphere(name, kSide);
    lc.set("forces.gravity", true)
        .set("run.end_time", 2e-3)
        .set("output.energy_interval", 2e-3)
        .set("output.trace_every", 20);
    lc.section(wall);
    // Just touching, pressed on by its weight within the first steps.
    lc.add({1, kRadius, {0.3e-3, 0.35e-3, z + kRadius}, {0.07, 0.05, 0.0}, {0.0, 0.0, 2e3}});
    return run_traced(lc, ctx.cases_dir());
  };
  const TracedRun plane = with("mesh_slide_plane", plane_entry("plane", {0, 0, z}, {0, 0, 1}));
  const double travelled = norm(plane.trace.particle(1).x.back() - plane.trace.particle(1).x[0]);
  for (const bool fan : {false, true}) {
    const std::string name = fan ? "mesh_slide_fan" : "mesh_slide_grid";
    const std::vector<Triangle> tris =
        fan ? fan_square(kSquare, 40, z) : grid_square(kSquare, 40, z);
    const TracedRun mesh = with(name, mesh_entry(ctx, name, tris));
    const double worst = largest_gap(plane, mesh);
    table.absolute(fmt::format("sliding over a {}: largest distance from the plane's trajectory",
                               fan ? "fan of 80 thin triangles" : "grid of 3,200 triangles"),
                   worst / kRadius, 0.0, kSameTrajectory, "R");
    csv.row({fan ? 1.0 : 0.0, travelled, worst});
  }
}

// A spinning sphere thrown along the diagonal into the corner of a mesh
// box (its floor and two sides): against three plane walls.
void corner(const Context& ctx, CheckTable& table, CsvOut& csv) {
  const double L = 4e-4;
  const Vec3 o{0.8e-3, 0.8e-3, 0.2e-3}, X = o + Vec3{L, 0, 0}, Y = o + Vec3{0, L, 0},
                                        Z = o + Vec3{0, 0, L}, XY = o + Vec3{L, L, 0},
                                        XZ = o + Vec3{L, 0, L}, YZ = o + Vec3{0, L, L};
  const auto with = [&](const std::string& name, const std::string& walls) {
    ListCase lc = one_sphere(name, kSide);
    lc.set("run.end_time", 4e-4).set("output.energy_interval", 4e-4).set("output.trace_every", 10);
    lc.section(walls);
    lc.add(
        {1, kRadius, o + Vec3{30e-6, 30.2e-6, 30.4e-6}, {-0.1, -0.1, -0.1}, {500.0, -200.0, 0.0}});
    return run_traced(lc, ctx.cases_dir());
  };
  const TracedRun planes = with("mesh_corner_planes", plane_entry("floor_plane", o, {0, 0, 1}) +
                                                          plane_entry("side_y", o, {0, 1, 0}) +
                                                          plane_entry("side_x", o, {1, 0, 0}));
  const TracedRun box =
      with("mesh_corner_box",
           mesh_entry(ctx, "mesh_corner_box",
                      {{o, X, XY}, {o, XY, Y}, {o, Z, XZ}, {o, XZ, X}, {o, Y, YZ}, {o, YZ, Z}}));
  const double worst = largest_gap(planes, box);
  // It met the three at once (the centre within R of each).
  bool all_three = false;
  for (const Vec3& x : box.trace.particle(1).x)
    all_three |= std::max({x.x - o.x, x.y - o.y, x.z - o.z}) < kRadius;
  table.absolute("thrown into a mesh box's corner: touches its three faces at once",
                 all_three ? 1.0 : 0.0, 1.0, 0.0);
  table.absolute("thrown into a mesh box's corner: largest distance from three planes' trajectory",
                 worst / kRadius, 0.0, kSameTrajectory, "R");
  csv.row({2.0, 0.0, worst});
}

// The Hamaker pull of a mesh at rest at surface gap h: flat (z = 1 mm)
// or tilted (normal (0, -0.28, 0.96)).
void attraction(const Context& ctx, double h, bool tilted, CheckTable& table, CsvOut& csv) {
  const laws::Material mat;
  constexpr double kCutoff = 100e-9;
  const Vec3 mid{0.5 * kSide, 0.5 * kSide, 0.5 * kSide};
  const Vec3 n = tilted ? Vec3{0.0, -0.28, 0.96} : Vec3{0.0, 0.0, 1.0};
  const std::string name = fmt::format("mesh_vdw_{}_{:g}nm", tilted ? "tilted" : "flat", h * 1e9);
  ListCase lc = one_sphere(name, kSide);
  lc.set("forces.vdw", true)
      .set("forces.vdw_floor", true)
      .set("material.vdw_cutoff", kCutoff)
      .set("run.end_time", 1e-7)
      .set("output.energy_interval", 1e-7);
  lc.section(
      mesh_entry(ctx, name, square_about(grid_square(kSquare, 6, 0.0), mid, n, {1.0, 0.0, 0.0})));
  // Over a face, off the grid's lines.
  const Vec3 foot =
      mid + Vec3{0.37 * kSquare / 6, 0.0, 0.0} + 0.21 * kSquare / 6 * cross(n, {1, 0, 0});
  lc.add({1, kRadius, foot + (kRadius + h) * n, {}, {}});
  const Simulation sim = make_simulation(lc);
  const double pull = -dot(sim.particles().force[0], n);
  const double gap = dot(sim.particles().position[0] - mid, n) - kRadius;
  const double expected =
      theory::hamaker_pull_plane(mat.hamaker, mat.min_separation, kCutoff, kRadius, gap);
  const std::string label =
      fmt::format("Hamaker pull of a {} mesh at h = {:g} nm", tilted ? "tilted" : "flat", h * 1e9);
  if (expected > 0.0) {
    table.relative(label, pull, expected, tilted ? kTiltedForceTol : kFlatForceTol, "N");
  } else {
    table.absolute(label + " (beyond the cut-off)", pull, 0.0, 0.0, "N");
  }
  csv.row({tilted ? 1.0 : 0.0, h, pull, expected});
}

void run(const Context& ctx, CheckTable& table) {
  CsvOut impacts(ctx.data_dir() / "mesh_walls_impact.csv",
                 "fan,speed_m_per_s,dt_s,duration_s,duration_hertz_s,max_overlap_m,"
                 "max_overlap_hertz_m,restitution");
  for (const double v : ctx.quick ? std::vector<double>{0.1} : std::vector<double>{0.01, 0.1, 1.0})
    for (const bool fan : {false, true}) impact(ctx, fan, v, table, impacts);
  CsvOut paths(ctx.data_dir() / "mesh_walls_paths.csv",
               "case,travelled_m,largest_distance_m");  // case: 0 grid, 1 fan, 2 corner
  slide(ctx, table, paths);
  corner(ctx, table, paths);
  CsvOut pulls(ctx.data_dir() / "mesh_walls_vdw.csv", "tilted,gap_m,pull_N,expected_N");
  for (const bool tilted : {false, true})
    for (const double h : {1e-9, 10e-9, 50e-9, 150e-9}) attraction(ctx, h, tilted, table, pulls);
}

constexpr const char* kDoc = R"md(
A mesh wall is a surface of triangles from an STL file (docs/PHYSICS.md
section 7, "Mesh walls"), whose contacts with a sphere are the local minima
of the centre's distance to the surface: over a flat surface one contact,
the plane's, whatever the triangulation. Each case is one sphere in a box
without the floor; the meshes are written as STL files beside the cases.

**Impact.** As the walls family's tilted plane (normal (0, -0.6, -0.8),
elastic, the automatic step), on a 1.6 mm square cut into a grid of 8 x 8
squares (the sphere meets it at a corner shared by six triangles) or into a
fan of 48 thin triangles from one corner: duration, peak overlap and
restitution against Hertz's with R* = R, m* = m, and the plane's
tolerances.

**Sliding over triangles.** A sphere under gravity, just touching the plane
z = 1 mm and sent at (0.07, 0.05, 0) m/s spinning at 2000 rad/s about z,
slides and rolls for 2 ms over a grid of 3,200 triangles and over a fan of
80 (the longest some 40 times as long as wide), crossing their edges and
corners: its trajectory against the same run on a plane wall. The face's
distance to a plane z = const is computed as the plane's (exact), so the
two runs do the same arithmetic: tolerance 1e-12 R, the rounding a
different order of one sum would leave.

**A box's corner.** A sphere thrown along the diagonal into the corner of
a mesh box (its floor and two sides, 6 triangles) meets all three at once:
three contacts of one mesh, each with its own tangential history, against
three plane walls. The mesh sums its contacts nearest first, the planes in
wall order: tolerance 1e-12 R.

**Attraction.** The sphere-plane Hamaker force (docs/PHYSICS.md eq. 10b)
of a sphere at rest over a face of a grid of triangles, at gaps of 1 nm
(clipped at h_min), 10, 50 and 150 nm (beyond the 100 nm cut-off): on a
mesh in z = 1 mm, the same arithmetic as the plane's (tolerance 1e-12); on
a tilted mesh, whose triangles' normals and corners carry the rounding of
the turn, some 1e-16 of the box's 2 mm against gaps of 1 nm: tolerance
1e-9.
)md";

}  // namespace

Family mesh_walls_family() {
  return {"mesh_walls",
          "Mesh walls: impact, sliding over triangles, a box's corner, attraction",
          run,
          kDoc,
          {}};
}

}  // namespace finepack::verify
