#include "setup/case_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "config/config_error.hpp"
#include "core/random.hpp"
#include "insertion/lattice.hpp"
#include "insertion/particle_csv.hpp"
#include "insertion/random_streams.hpp"
#include "laws/hamaker.hpp"
#include "model/parts.hpp"

namespace finepack {
namespace {

LatticeSpec lattice_spec(const CaseConfig& c) {
  LatticeSpec s;
  s.nx = c.insertion.cells[0];
  s.ny = c.insertion.cells[1];
  s.nz = c.insertion.cells[2];
  s.cell_factor = c.insertion.cell_factor;
  s.z_offset = c.insertion.base;
  s.velocity_jitter = c.insertion.velocity_jitter;
  s.position_jitter = c.insertion.position_jitter;
  s.seed = static_cast<std::uint64_t>(c.insertion.seed);
  return s;
}

Particles read_list(const CaseConfig& c, const Domain& domain) {
  ParticleCsvOptions options = particle_list_options(c);
  options.overlap_domain = domain;
  options.overlap_tolerance = c.insertion.overlap_tolerance;
  if (!c.insertion.inline_csv.empty()) {
    return parse_particle_csv(c.insertion.inline_csv, c.material.density, options,
                              c.source + " (insertion.inline_csv)");
  }
  std::filesystem::path file = c.insertion.file;
  if (file.is_relative() && !c.source.empty() && c.source.front() != '<') {
    file = std::filesystem::path(c.source).parent_path() / file;
  }
  return read_particle_csv(file, c.material.density, options);
}

// The seed of material m's diameters: the case's for the first, so that a
// case of one material draws what it drew before materials existed.
std::uint64_t material_seed(std::uint64_t seed, std::size_t m) {
  return seed + static_cast<std::uint64_t>(m) * 0x9E3779B97F4A7C15ull;
}

// The number of the lattice's `sites` each material takes: its fraction of
// them, rounded by largest remainder (ties to the first), so they add up.
std::vector<std::size_t> material_counts(const std::vector<double>& fractions, std::size_t sites) {
  std::vector<std::size_t> counts(fractions.size());
  std::vector<double> remainder(fractions.size());
  std::size_t placed = 0;
  for (std::size_t m = 0; m < fractions.size(); ++m) {
    const double exact = fractions[m] * static_cast<double>(sites);
    counts[m] = static_cast<std::size_t>(std::floor(exact));
    remainder[m] = exact - static_cast<double>(counts[m]);
    placed += counts[m];
  }
  while (placed < sites) {
    const std::size_t m = static_cast<std::size_t>(
        std::max_element(remainder.begin(), remainder.end()) - remainder.begin());
    ++counts[m];
    remainder[m] = -1.0;
    ++placed;
  }
  return counts;
}

struct LatticeSpheres {
  std::vector<double> diameters;
  std::vector<std::uint16_t> materials;
  std::vector<double> densities;  // per material
  std::string description;
};

// The lattice's spheres, material by material: one material's from the
// case's size distribution; several materials' each from its own
// ([materials.particles]) or the case's.
LatticeSpheres lattice_spheres(const CaseConfig& c, std::size_t sites, std::uint64_t seed) {
  LatticeSpheres out;
  if (c.materials.empty()) {
    const SizeDistribution dist = size_distribution(c);
    out.description = describe(dist);
    out.diameters = sample_diameters(dist, sites, seed);
    out.materials.assign(sites, 0);
    out.densities = {c.material.density};
    return out;
  }
  std::vector<double> fractions;
  for (const MaterialEntry& m : c.materials)
    fractions.push_back(c.materials.size() == 1 && m.fraction < 0.0 ? 1.0
                                                                    : std::max(m.fraction, 0.0));
  const std::vector<std::size_t> counts = material_counts(fractions, sites);
  std::vector<std::string> parts;
  for (std::size_t m = 0; m < c.materials.size(); ++m) {
    const MaterialEntry& entry = c.materials[m];
    out.densities.push_back(entry.constants.density);
    if (counts[m] == 0) continue;
    const SizeDistribution dist =
        size_distribution(entry.particles ? *entry.particles : c.particles, entry.where);
    const std::vector<double> d = sample_diameters(dist, counts[m], material_seed(seed, m));
    out.diameters.insert(out.diameters.end(), d.begin(), d.end());
    out.materials.insert(out.materials.end(), counts[m], static_cast<std::uint16_t>(m));
    parts.push_back(fmt::format("{} {} ({:.4g}%): {}", counts[m], entry.name,
                                100.0 * static_cast<double>(counts[m]) / static_cast<double>(sites),
                                describe(dist)));
  }
  out.description = fmt::format("{}", fmt::join(parts, "; "));
  return out;
}

// The pour's plan ([pour]): its region, checked inside the box and roomy
// enough for a batch, and its pool of spheres drawn as a lattice's (each
// material its share, the sizes its distribution's), shuffled.
PourPlan pour_plan(const CaseConfig& c, const Domain& domain, const Particles& initial) {
  const PourConfig& in = c.pour;
  const std::string key = in.region_box.empty() ? "pour.region_cylinder" : "pour.region_box";
  PourPlan plan;
  plan.region = *region_from(in.region_box, in.region_cylinder);
  const auto [lo, hi] = plan.region.bounds();
  if (lo.x < 0.0 || lo.y < 0.0 || hi.x > domain.lx || hi.y > domain.ly ||
      (domain.floor && lo.z < 0.0) || lo.z < domain.outlet_z) {
    throw ConfigError(fmt::format(
        "{}: '{}' reaches outside the box (x in [{:g}, {:g}], y in [{:g}, {:g}] m, the box {:g} x "
        "{:g} m{})",
        c.source, key, lo.x, hi.x, lo.y, hi.y, domain.lx, domain.ly,
        domain.floor ? ", above the floor at z = 0" : ""));
  }
  plan.start = in.start;
  plan.stop = in.stop ? *in.stop : c.run.end_time;
  plan.interval = in.interval;
  plan.rate = in.rate;
  plan.mass_rate = in.mass_rate;
  plan.velocity = {in.velocity[0], in.velocity[1], in.velocity[2]};
  // The pool's own key: a pour with the insertion's seed draws other sizes
  // than its lattice.
  plan.seed =
      static_cast<std::uint64_t>(in.seed < 0 ? c.insertion.seed : in.seed) ^ 0x5851F42D4C957F2Dull;
  plan.floor = domain.floor;
  for (const std::int64_t id : initial.user_id) plan.first_id = std::max(plan.first_id, id + 1);

  const double duration = plan.stop - plan.start;
  const auto pool_of = [&](std::size_t n) {
    // A bimodal distribution splits its count exactly: the next count that
    // splits (at most n1 + n2 further).
    for (std::size_t tries = 0;; ++tries, ++n) {
      try {
        return lattice_spheres(c, n, plan.seed);
      } catch (const std::invalid_argument&) {
        if (tries > 10000) throw;
      }
    }
  };
  const auto mean_mass = [](const LatticeSpheres& s) {
    double m = 0.0;
    for (std::size_t i = 0; i < s.diameters.size(); ++i)
      m += std::numbers::pi / 6.0 * std::pow(s.diameters[i], 3) * s.densities[s.materials[i]];
    return m / static_cast<double>(s.diameters.size());
  };
  std::size_t n = 0;
  if (plan.rate > 0.0) {
    n = static_cast<std::size_t>(std::ceil(plan.rate * duration));
  } else {  // by mass: a pool a tenth larger than the mean mass makes due
    n = static_cast<std::size_t>(
        std::ceil(1.1 * plan.mass_rate * duration / mean_mass(pool_of(4096))) + 16);
  }
  if (n == 0 || n > 100'000'000) {
    throw ConfigError(
        fmt::format("{}: the pour places {} spheres from {:g} to {:g} s; a pour "
                    "places between 1 and 10^8",
                    c.source, n, plan.start, plan.stop));
  }
  const LatticeSpheres pool = pool_of(n);
  n = pool.diameters.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  for (std::size_t i = n; i-- > 1;) {  // Fisher-Yates
    const auto j = static_cast<std::size_t>(uniform01(plan.seed, random_stream::kPourOrder, i) *
                                            static_cast<double>(i + 1));
    std::swap(order[i], order[std::min(j, i)]);
  }
  for (const std::size_t i : order) {
    plan.radius.push_back(0.5 * pool.diameters[i]);
    plan.material.push_back(pool.materials[i]);
    plan.density.push_back(pool.densities[pool.materials[i]]);
  }
  const double d_max = 2.0 * *std::max_element(plan.radius.begin(), plan.radius.end());
  if (hi.z - lo.z <= d_max ||
      (plan.region.kind == Region::Kind::kCylinder ? 2.0 * plan.region.radius <= d_max
                                                   : std::min(hi.x - lo.x, hi.y - lo.y) <= d_max)) {
    throw ConfigError(
        fmt::format("{}: '{}' is too small to hold a sphere of {:.4g} m", c.source, key, d_max));
  }
  // Random sequential addition jams near a solid fraction of 0.38: a batch
  // must leave the region room.
  constexpr double kMostFilled = 0.3;
  double volume = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    volume += 4.0 / 3.0 * std::numbers::pi * std::pow(plan.radius[i], 3);
  const double batch = std::min(1.0, plan.interval / duration) * volume;
  if (batch > kMostFilled * plan.region.volume()) {
    throw ConfigError(fmt::format(
        "{}: a batch of the pour ({:.3g} m^3 of spheres every {:g} s) would fill {:.0f} % of "
        "'{}' ({:.3g} m^3); random placing jams near 38 %: a larger region, a shorter "
        "pour.interval or a lower rate",
        c.source, batch, plan.interval, 100.0 * batch / plan.region.volume(), key,
        plan.region.volume()));
  }
  return plan;
}

// The lattice's spheres wholly inside the vertical cylinder of
// insertion.region_radius (a container's contents), tagged anew in their
// order.
Particles inside_region(const CaseConfig& c, const Particles& all, const Domain& domain,
                        const model::MaterialSet& materials) {
  const std::vector<double>& at = c.insertion.region_center;
  const double cx = at.empty() ? 0.5 * domain.lx : at[0], cy = at.empty() ? 0.5 * domain.ly : at[1];
  Particles kept;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Vec3& x = all.position[i];
    if (std::hypot(x.x - cx, x.y - cy) + all.radius[i] > c.insertion.region_radius) continue;
    kept.add(all.radius[i], materials.materials[all.material[i]].density, x, all.velocity[i],
             all.omega[i], -1, all.material[i]);
  }
  if (kept.size() == 0) {
    throw ConfigError(fmt::format(
        "{}: no lattice sphere lies inside insertion.region_radius = {:g} m about ({:g}, {:g}) m "
        "(the box is {:g} x {:g} m)",
        c.source, c.insertion.region_radius, cx, cy, domain.lx, domain.ly));
  }
  return kept;
}

// The case's [[walls]] as the engine takes them: directions made unit
// vectors, meshes binned for queries `within` (m) of a centre.
std::vector<Wall> engine_walls(const CaseConfig& c, double within) {
  std::vector<Wall> walls;
  for (const WallEntry& e : c.walls) {
    Wall w = e.wall;
    w.axis = w.axis / norm(w.axis);
    if (w.mesh) {
      auto binned = std::make_shared<TriangleMesh>(*w.mesh);
      binned->bin(within);
      w.mesh = std::move(binned);
    }
    if (w.size[0] > 0.0) {  // the plate's first side, in its plane
      const Vec3 side = w.first_side - dot(w.first_side, w.axis) * w.axis;
      if (!(norm(side) > 1e-9 * norm(w.first_side))) {
        throw ConfigError(
            fmt::format("{}: wall '{}': 'first_side' lies along the normal", e.where, w.name));
      }
      w.first_side = side / norm(side);
    }
    if (norm2(w.motion.direction) > 0.0)
      w.motion.direction = w.motion.direction / norm(w.motion.direction);
    w.motion.servo.direction = w.axis;
    walls.push_back(w);
  }
  return walls;
}

// No sphere may start overlapping a wall: its first step would fire it off.
void check_walls_clear(const CaseConfig& c, const std::vector<Wall>& walls, const Particles& p) {
  std::vector<PlacedWall> at_start;
  place_walls(walls, 0.0, at_start);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      // The overlap a particle list may have between two spheres
      // (insertion.overlap_tolerance, of the touching distance: here R), as
      // a settled bed has on its floor; at least the rounding of a sphere
      // set touching.
      const double accepted = std::max(c.insertion.overlap_tolerance, 1e-9) * p.radius[i];
      double gap = 0.0;
      if (walls[w].mesh) {
        WallPoint near[kMeshContacts];
        if (mesh_points(at_start[w], p.position[i], p.radius[i] - accepted, near) == 0) continue;
        gap = near[0].distance - p.radius[i];
      } else {
        gap = nearest_point(at_start[w], p.position[i]).distance - p.radius[i];
      }
      if (gap < -accepted) {
        throw ConfigError(fmt::format(
            "{}: wall '{}' overlaps particle {} at the start (its surface {:.4g} m inside the "
            "sphere, more than insertion.overlap_tolerance = {:g} of its radius); move the wall "
            "or the particles",
            c.walls[w].where, walls[w].name, p.user_id[i], -gap, c.insertion.overlap_tolerance));
      }
    }
  }
}

}  // namespace

model::MaterialSet material_set(const CaseConfig& c) {
  model::MaterialSet set;
  if (c.materials.empty()) {
    set.materials = {c.material};
    set.walls.assign(c.walls.size(), 0);
    return set;
  }
  set.names.clear();
  set.materials.clear();
  for (const MaterialEntry& m : c.materials) {
    set.names.push_back(m.name);
    set.materials.push_back(m.constants);
  }
  for (const MaterialPairEntry& p : c.material_pairs) {
    set.pair_table.push_back({static_cast<std::uint16_t>(set.find(p.first)),
                              static_cast<std::uint16_t>(set.find(p.second)), p.values});
  }
  if (!c.domain.floor_material.empty())
    set.floor = static_cast<std::uint16_t>(set.find(c.domain.floor_material));
  for (const WallEntry& w : c.walls)
    set.walls.push_back(w.material.empty() ? 0 : static_cast<std::uint16_t>(set.find(w.material)));
  return set;
}

std::vector<std::string> material_names(const CaseConfig& config) {
  std::vector<std::string> names;
  for (const MaterialEntry& m : config.materials) names.push_back(m.name);
  return names;
}

ParticleCsvOptions particle_list_options(const CaseConfig& config) {
  ParticleCsvOptions options;
  for (const MaterialEntry& m : config.materials) {
    options.material_names.push_back(m.name);
    options.material_densities.push_back(m.constants.density);
  }
  return options;
}

SizeDistribution size_distribution(const CaseConfig& config) {
  return size_distribution(config.particles, config.source);
}

SizeDistribution size_distribution(const ParticleConfig& p, const std::string& where) {
  SizeDistribution d;
  if (p.distribution == "monosized")
    d = Monosized{p.diameter};
  else if (p.distribution == "bimodal")
    d = Bimodal{p.d1, p.d2, p.ratio[0], p.ratio[1]};
  else if (p.distribution == "gaussian")
    d = Gaussian{p.mean, p.deviation, p.d_min, p.d_max};
  else if (p.distribution == "lognormal")
    d = Lognormal{p.median, p.geometric_std, p.d_min, p.d_max};
  else {
    d = Tabulated{p.table_diameters, p.table_cumulative,
                  p.table_basis == "volume" ? CumulativeBasis::Volume : CumulativeBasis::Number};
  }
  try {
    validate(d);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}: particles: {}", where, e.what()));
  }
  return d;
}

// The force settings of the case with its reaches resolved: the vdW
// cut-off (given, or where the attraction falls to a small fraction of the
// smallest weight) and the normal part's reach (JKR's: the break overlap of
// the largest pair, or of the largest sphere on the floor), for spheres of
// radii r_min..r_max (m) of the materials `sphere_materials`.
ForceSettings resolve_forces(const CaseConfig& c, model::MaterialSet materials,
                             std::vector<std::uint16_t> sphere_materials, double r_min,
                             double r_max) {
  ForceSettings f;
  f.laws = c.laws;
  f.gravity = c.domain.gravity;
  f.materials = std::move(materials);
  model::MaterialSet& set = f.materials;
  set.sphere_materials = std::move(sphere_materials);
  model::NormalParts::visit(c.laws.normal_law, [&]<class N>() {
    if (N::kAdhesive && c.laws.vdw) {
      throw ConfigError(
          fmt::format("{}: forces.normal_law = \"{}\" already holds the spheres' adhesion; "
                      "set forces.vdw = false (Hamaker's attraction would count it twice)",
                      c.source, N::kName));
    }
    if (N::kAdhesive && !c.laws.normal) {
      throw ConfigError(fmt::format("{}: forces.normal_law = \"{}\" needs forces.normal = true",
                                    c.source, N::kName));
    }
  });
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;
  const bool floor_vdw = c.domain.floor && c.laws.vdw_floor;
  // The walls' attraction (the floor's or another wall's).
  const bool walls_vdw = c.laws.vdw_floor && (c.domain.floor || !c.walls.empty());
  if (c.laws.vdw) {
    double density = INFINITY;
    for (const std::uint16_t a : set.sphere_materials)
      density = std::min(density, set.materials[a].density);
    const double m_min = 4.0 / 3.0 * std::numbers::pi * std::pow(r_min, 3) * density;
    // The strongest pair's cut-off: of the spheres' pairs of materials and,
    // with the floor's attraction, each with the floor (a plane pulls
    // harder than a sphere of the same constants: for one material the
    // floor's is the cut-off).
    double cutoff = 0.0;
    for (const std::uint16_t a : set.sphere_materials) {
      for (const std::uint16_t b : set.sphere_materials) {
        const laws::MaterialPair p = set.pair(a, b);
        // Reference force: the smallest weight, or without gravity the
        // smallest contact adhesion.
        const double reference =
            g > 0.0 ? m_min * g
                    : laws::hamaker_force_near_contact(p.hamaker, 0.5 * r_min, p.min_separation);
        if (!walls_vdw)
          cutoff = std::max(cutoff,
                            auto_vdw_cutoff(p.hamaker, p.min_separation, r_max, false, reference));
        for (std::size_t wall = floor_vdw ? 0 : 1; walls_vdw && a == b && wall < set.wall_count();
             ++wall) {
          const laws::MaterialPair w = set.pair(a, set.wall(wall));
          cutoff = std::max(cutoff,
                            auto_vdw_cutoff(w.hamaker, w.min_separation, r_max, true, reference));
        }
      }
    }
    f.reaches.cutoff = c.vdw_cutoff ? *c.vdw_cutoff : cutoff;
  }
  // The largest R*, where a reach grows with it: a sphere on the floor, or
  // two of the largest.
  model::with_model(f.laws, [&]<class Model>() {
    for (const std::uint16_t a : set.sphere_materials) {
      for (const std::uint16_t b : set.sphere_materials) {
        const auto pair = Model::constants(set.pair(a, b), f.laws, f.reaches, 0.0);
        f.reaches.normal =
            std::max(f.reaches.normal, Model::Normal::reach(pair.normal, 0.5 * r_max));
      }
      for (std::size_t w = c.domain.floor ? 0 : 1; w < set.wall_count(); ++w) {
        const auto wall = Model::constants(set.pair(a, set.wall(w)), f.laws, f.reaches, 0.0);
        f.reaches.normal = std::max(f.reaches.normal, Model::Normal::reach(wall.normal, r_max));
      }
    }
  });
  return f;
}

PreparedCase prepare_case(const CaseConfig& c) {
  PreparedCase out;
  const model::MaterialSet materials = material_set(c);
  try {
    if (c.insertion.method == "lattice") {
      const LatticeSpec spec = lattice_spec(c);
      validate(spec);
      const LatticeSpheres spheres = lattice_spheres(c, site_count(spec), spec.seed);
      out.size_description = spheres.description;
      InsertionResult ins =
          insert_lattice(spec, spheres.diameters, spheres.materials, spheres.densities);
      out.particles = std::move(ins.particles);
      out.domain = ins.domain;
      if (c.insertion.region_radius > 0.0)
        out.particles = inside_region(c, out.particles, out.domain, materials);
    } else {
      out.domain.lx = c.domain.box[0];
      out.domain.ly = c.domain.box[1];
      out.domain.floor = c.domain.floor;
      if (c.insertion.method == "list") {
        out.particles = read_list(c, out.domain);
        out.size_description = "explicit particle list";
      } else {  // "none": the pour brings them
        out.size_description = "poured: " + describe(size_distribution(c));
      }
    }
  } catch (const ParticleCsvError& e) {
    throw ConfigError(e.what());
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("{}: {}", c.source, e.what()));
  }
  out.domain.floor = c.domain.floor;
  if (out.particles.size() == 0 && !c.pour.on())
    throw ConfigError(fmt::format("{}: the case has no particles", c.source));
  if (c.domain.outlet_z) out.domain.outlet_z = *c.domain.outlet_z;
  out.domain.periodic_x = c.domain.x == "periodic";
  out.domain.periodic_y = c.domain.y == "periodic";
  for (std::size_t i = 0; i < out.particles.size(); ++i) {
    const Vec3& x = out.particles.position[i];
    if (!out.domain.leaves(x)) continue;
    throw ConfigError(
        x.z < out.domain.outlet_z
            ? fmt::format("{}: particle {} starts below domain.outlet_z = {:g} m (its centre at z "
                          "= {:g} m)",
                          c.source, out.particles.user_id[i], out.domain.outlet_z, x.z)
            : fmt::format("{}: particle {} starts outside the box's open sides (its centre at "
                          "({:g}, {:g}) m, the box {:g} x {:g} m)",
                          c.source, out.particles.user_id[i], x.x, x.y, out.domain.lx,
                          out.domain.ly));
  }

  out.r_min = std::numeric_limits<double>::infinity();
  for (const double r : out.particles.radius) {
    out.r_min = std::min(out.r_min, r);
    out.r_max = std::max(out.r_max, r);
  }
  // The neighbour grid has one layer of cells per two diameters of height:
  // a bed millions of diameters tall is a unit mistake, not a packing.
  double z_lo = out.particles.size() > 0 ? out.particles.position[0].z : 0.0, z_hi = z_lo;
  for (const Vec3& x : out.particles.position) {
    z_lo = std::min(z_lo, x.z);
    z_hi = std::max(z_hi, x.z);
  }
  constexpr double kMaxHeightInDiameters = 1e5;
  if (z_hi - z_lo > kMaxHeightInDiameters * 2.0 * out.r_max) {
    throw ConfigError(
        fmt::format("{}: the particles span {:.4g} m in height, more than {:.0e} diameters; "
                    "positions are in metres",
                    c.source, z_hi - z_lo, kMaxHeightInDiameters));
  }
  if (c.pour.on()) {
    out.pour = pour_plan(c, out.domain, out.particles);
    const auto [rmin_pour, rmax_pour] =
        std::minmax_element(out.pour->radius.begin(), out.pour->radius.end());
    out.r_min = std::min(out.r_min, *rmin_pour);
    out.r_max = std::max(out.r_max, *rmax_pour);
  }
  out.monosized = out.r_max - out.r_min <= 1e-12 * out.r_max;

  std::vector<std::uint8_t> used(materials.size(), 0);
  for (const std::uint16_t m : out.particles.material) used[m] = 1;
  if (out.pour)
    for (const std::uint16_t m : out.pour->material) used[m] = 1;
  std::vector<std::uint16_t> sphere_materials;
  for (std::size_t m = 0; m < used.size(); ++m)
    if (used[m]) sphere_materials.push_back(static_cast<std::uint16_t>(m));
  out.forces = resolve_forces(c, materials, std::move(sphere_materials), out.r_min, out.r_max);
  ForceSettings& f = out.forces;
  // A mesh is queried within a sphere's radius and the walls' reach.
  f.walls = engine_walls(c, out.r_max + f.reaches.reach());
  check_walls_clear(c, f.walls, out.particles);
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;

  // Largest expected impact: the initial speeds plus a fall from the top.
  double z_top = 0.0, v_max = 0.0;
  for (std::size_t i = 0; i < out.particles.size(); ++i) {
    z_top = std::max(z_top, out.particles.position[i].z);
    v_max = std::max(v_max, norm(out.particles.velocity[i]));
  }
  if (out.pour) {  // a poured sphere's fall from the region's top
    const Vec3 v = out.pour->velocity;
    z_top = std::max(z_top, out.pour->region.hi.z);
    v_max = std::max(v_max, norm(v));
  }
  out.fall_speed = v_max + std::sqrt(2.0 * g * z_top);
  TimeStepInputs ts{out.r_min, out.r_max, out.fall_speed, c.domain.floor,
                    f.materials.sphere_materials};
  out.time_step = safe_time_step(f.materials, c.laws, f.reaches, ts);
  if (c.run.dt) {
    f.dt = *c.run.dt;
    if (f.dt > out.time_step.safe_dt && !c.run.force_dt) {
      throw ConfigError(fmt::format(
          "{}: 'run.dt' = {:.4g} s is above the safe time step {:.4g} s (set by the {}).\n{}\n"
          "Use a smaller dt, dt = \"auto\", or set run.force_dt = true to run anyway.",
          c.source, f.dt, out.time_step.safe_dt, out.time_step.limited_by,
          out.time_step.explanation));
    }
  } else {
    f.dt = out.time_step.safe_dt;
  }

  out.neighbor.skin.automatic = c.neighbor.auto_skin;
  out.neighbor.skin.max_skin = c.neighbor.skin * 2.0 * out.r_min;
  out.neighbor.skin.min_skin = c.neighbor.min_skin * 2.0 * out.r_min;
  out.neighbor.skin.diameter = 2.0 * out.r_min;
  out.neighbor.sort_particles = c.neighbor.sort;

  // The minimum image must be the only image within the interaction range.
  const double range = interaction_range(out.r_max, f.reaches.reach(), out.neighbor.skin.max_skin);
  if (out.domain.lx < 2.0 * range || out.domain.ly < 2.0 * range) {
    throw ConfigError(
        fmt::format("{}: the periodic box {:.4g} x {:.4g} m is too small for spheres of {:.4g} m: "
                    "it must be at least "
                    "twice the interaction range, {:.4g} m; use a wider box (more lattice cells in "
                    "x and y, or a "
                    "larger domain.box)",
                    c.source, out.domain.lx, out.domain.ly, 2.0 * out.r_max, 2.0 * range));
  }
  return out;
}

ForceSettings live_forces(const CaseConfig& c, const PreparedCase& prep,
                          const ForceSettings& running) {
  ForceSettings f = resolve_forces(c, material_set(c), running.materials.sphere_materials,
                                   prep.r_min, prep.r_max);
  // The walls are the run's (an edit cannot change them): a mesh is read
  // and binned again only where the reach it is queried within changed.
  if (f.reaches.reach() == running.reaches.reach()) {
    f.walls = running.walls;
  } else {
    f.walls = engine_walls(c, prep.r_max + f.reaches.reach());
    if (f.walls.size() != running.walls.size())
      throw ConfigError(fmt::format("{}: the walls are set at the start", c.source));
    for (std::size_t w = 0; w < f.walls.size(); ++w) {
      f.walls[w].motion.servo_state = running.walls[w].motion.servo_state;
      f.walls[w].motion.drive = running.walls[w].motion.drive;
    }
  }
  f.dt = running.dt;
  const TimeStepReport safe = safe_time_step(
      f.materials, c.laws, f.reaches,
      {prep.r_min, prep.r_max, prep.fall_speed, c.domain.floor, f.materials.sphere_materials});
  if (f.dt > safe.safe_dt && !c.run.force_dt) {
    throw ConfigError(fmt::format(
        "{}: with this edit the run's time step {:.4g} s is above the safe one, {:.4g} s (set "
        "by the {}); the time step cannot change mid-run: start the case with a smaller "
        "run.dt, or set run.force_dt = true",
        c.source, f.dt, safe.safe_dt, safe.limited_by));
  }
  return f;
}

}  // namespace finepack
