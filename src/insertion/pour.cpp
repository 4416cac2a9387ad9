#include "insertion/pour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <unordered_map>

#include "boundary/wall.hpp"
#include "core/random.hpp"
#include "insertion/random_streams.hpp"
#include "parallel/comm.hpp"

namespace finepack {

std::uint64_t PourPlan::due_by(std::uint64_t k) const {
  const double until = std::min(batch_time(k) + interval, stop) - start;
  const auto pool = static_cast<std::uint64_t>(radius.size());
  if (rate > 0.0) return std::min(pool, static_cast<std::uint64_t>(std::floor(rate * until)));
  // By mass: the pool's spheres in order while their mass stays within the
  // rate's (the first that would exceed it waits for the next batch).
  const double mass_due = mass_rate * until;
  double mass = 0.0;
  std::uint64_t n = 0;
  for (; n < pool; ++n) {
    mass += 4.0 / 3.0 * std::numbers::pi * std::pow(radius[n], 3) * density[n];
    if (mass > mass_due) break;
  }
  return n;
}

namespace {

// The spheres already in and near the region, in cells at least the
// largest touching distance wide, so that a trial place is checked
// against a few. Along a periodic side the cells divide the box and wrap.
class Neighbours {
 public:
  Neighbours(const Domain& domain, double cell) : domain_(domain) {
    axes_[0] = axis(domain.periodic_x, domain.lx, cell);
    axes_[1] = axis(domain.periodic_y, domain.ly, cell);
    axes_[2] = axis(false, 0.0, cell);
  }

  void add(const Vec3& x, double r) {
    spheres_.push_back({x, r});
    const auto c = index(x);
    cells_[pack(c[0], c[1], c[2])].push_back(spheres_.size() - 1);
  }

  [[nodiscard]] bool clear(const Vec3& x, double r) const {
    const auto c = index(x);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (const std::size_t s : it->second) {
            const Vec3 d = domain_.minimum_image(x - spheres_[s].position);
            const double touch = r + spheres_[s].radius;
            if (norm2(d) < touch * touch) return false;
          }
        }
      }
    }
    return true;
  }

 private:
  struct Axis {
    double width;       // m
    std::int64_t wrap;  // cells across a periodic side (0: open)
  };
  static Axis axis(bool periodic, double length, double cell) {
    if (!periodic) return {cell, 0};
    const auto n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(length / cell)));
    return {length / static_cast<double>(n), n};
  }
  [[nodiscard]] std::array<std::int64_t, 3> index(Vec3 x) const {
    domain_.wrap(x);
    const double u[3] = {x.x, x.y, x.z};
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = static_cast<std::int64_t>(std::floor(u[a] / axes_[a].width));
    return c;
  }
  [[nodiscard]] std::uint64_t pack(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    const std::int64_t c[3] = {ix, iy, iz};
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      std::int64_t v = c[a];
      if (axes_[a].wrap > 0) v = ((v % axes_[a].wrap) + axes_[a].wrap) % axes_[a].wrap;
      key |= (static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF) << (21 * a);
    }
    return key;
  }

  const Domain& domain_;
  std::array<Axis, 3> axes_{};
  std::vector<Simulation::Sphere> spheres_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// A uniform place for a sphere of radius r wholly inside the region, from
// three uniforms u (in [0, 1)); false where the region cannot hold it.
bool place_in(const Region& g, double r, const double u[3], Vec3& x) {
  const double z0 = g.lo.z + r, z1 = g.hi.z - r;
  if (!(z1 > z0)) return false;
  x.z = z0 + u[2] * (z1 - z0);
  if (g.kind == Region::Kind::kBox) {
    const double x0 = g.lo.x + r, x1 = g.hi.x - r, y0 = g.lo.y + r, y1 = g.hi.y - r;
    if (!(x1 > x0 && y1 > y0)) return false;
    x.x = x0 + u[0] * (x1 - x0);
    x.y = y0 + u[1] * (y1 - y0);
    return true;
  }
  const double room = g.radius - r;
  if (!(room > 0.0)) return false;
  // Uniform over the disk: the radius as the square root of a uniform.
  const double rho = room * std::sqrt(u[0]), phi = 2.0 * std::numbers::pi * u[1];
  x.x = g.cx + rho * std::cos(phi);
  x.y = g.cy + rho * std::sin(phi);
  return true;
}

bool clear_of_walls(const std::vector<PlacedWall>& walls, const Vec3& x, double r) {
  for (const PlacedWall& w : walls) {
    if (w.mesh) {
      WallPoint near[kMeshContacts];
      if (mesh_points(w, x, r, near) > 0) return false;
    } else if (nearest_point(w, x).distance < r) {
      return false;
    }
  }
  return true;
}

// The placed spheres as the root sends them: index in the pool and place.
struct Placed {
  std::uint64_t index;
  Vec3 position;
};

}  // namespace

std::size_t pour_batch(Simulation& sim, const PourPlan& plan, PourState& state) {
  const std::uint64_t k = state.batches++;
  const std::uint64_t due = plan.due_by(k);
  if (due <= state.next) return 0;
  double r_max = 0.0;
  for (std::uint64_t i = state.next; i < due; ++i) r_max = std::max(r_max, plan.radius[i]);
  // Every sphere that a place in the region could touch.
  const auto [lo, hi] = plan.region.bounds();
  const double margin = r_max + sim.max_radius();
  const std::vector<Simulation::Sphere> near =
      sim.spheres_near(0.5 * (lo + hi), 0.5 * (hi - lo) + Vec3{margin, margin, margin});

  std::vector<Placed> placed;
  if (parallel::is_root()) {
    Neighbours taken(sim.domain(), 2.0 * std::max(r_max, sim.max_radius()));
    for (const Simulation::Sphere& s : near) taken.add(s.position, s.radius);
    std::vector<PlacedWall> walls;
    place_walls(sim.force_settings().walls, sim.time(), walls);
    for (std::uint64_t i = state.next; i < due; ++i) {
      const double r = plan.radius[i];
      bool found = false;
      Vec3 x;
      for (int a = 0; a < kPourAttempts && !found; ++a) {
        // Sphere i's trial a of batch k: its own draws, whatever the
        // spheres before it took.
        const std::uint64_t trial = ((k * plan.radius.size() + i) * kPourAttempts + a) * 3;
        const double u[3] = {uniform01(plan.seed, random_stream::kPourPlace, trial),
                             uniform01(plan.seed, random_stream::kPourPlace, trial + 1),
                             uniform01(plan.seed, random_stream::kPourPlace, trial + 2)};
        found = place_in(plan.region, r, u, x) && (!plan.floor || x.z >= r) && taken.clear(x, r) &&
                clear_of_walls(walls, x, r);
      }
      if (!found) break;  // it and the rest wait for the next batch
      taken.add(x, r);
      placed.push_back({i, x});
    }
  }
  if (!sim.partition().whole()) {  // the root's places, on every process
    std::string bytes(placed.size() * sizeof(Placed), '\0');
    if (!placed.empty()) std::memcpy(bytes.data(), placed.data(), bytes.size());
    bytes = parallel::from_root(bytes);
    placed.resize(bytes.size() / sizeof(Placed));
    if (!placed.empty()) std::memcpy(placed.data(), bytes.data(), bytes.size());
  }

  Particles more;
  for (const Placed& p : placed) {
    const std::uint64_t i = p.index;
    more.add(plan.radius[i], plan.density[i], p.position, plan.velocity, {},
             plan.first_id + static_cast<std::int64_t>(i), plan.material[i]);
    state.mass_in += more.mass.back();
  }
  state.next += placed.size();
  if (!placed.empty()) sim.insert(more);
  return placed.size();
}

}  // namespace finepack
