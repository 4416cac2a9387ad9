#include "setup/time_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "laws/hamaker.hpp"

namespace finepack {
namespace {

constexpr double kRayleighFraction = 0.2;

double sphere_mass(double r, double density) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
}

// The pairs whose collisions end soonest, for the spheres of materials a
// and b: the smallest with the smallest, the smallest with the largest;
// and for material a the smallest sphere on the floor (the stiffest
// partner). Of one material, the pair of equal spheres has R* = R / 2 and
// m* = m / 2.
struct ScalesOf {
  laws::PairScale smallest, unequal, wall;
};
ScalesOf pair_scales(const laws::Material& a, const laws::Material& b, const TimeStepInputs& in,
                     double speed) {
  const double ma = sphere_mass(in.r_min, a.density), mb = sphere_mass(in.r_min, b.density);
  const double m_large = sphere_mass(in.r_max, b.density);
  const double rr = in.r_min * in.r_max / (in.r_min + in.r_max);
  const double mm = ma * m_large / (ma + m_large);
  const double m_eff = a.density == b.density ? 0.5 * ma : ma * mb / (ma + mb);
  return {{0.5 * in.r_min, m_eff, speed}, {rr, mm, speed}, {in.r_min, ma, speed}};
}

}  // namespace

TimeStepReport safe_time_step(const model::MaterialSet& set, const laws::LawSwitches& laws,
                              const model::Reaches& reaches, const TimeStepInputs& in) {
  TimeStepReport r;
  r.rayleigh_time = std::numeric_limits<double>::infinity();
  for (const std::uint16_t a : in.sphere_materials) {
    const laws::Material& m = set.materials[a];
    r.rayleigh_time = std::min(r.rayleigh_time, std::numbers::pi * in.r_min *
                                                    std::sqrt(m.density / m.shear_modulus()) /
                                                    (0.1631 * m.poisson_ratio + 0.8766));
  }
  model::with_model(laws, [&]<class Model>() {
    // Each pair of the spheres' materials, and each with each wall's.
    struct Pair {
      typename Model::Constants c;
      laws::PairScale scale;
    };
    std::vector<Pair> pairs, walls;
    for (const std::uint16_t a : in.sphere_materials) {
      for (const std::uint16_t b : in.sphere_materials) {
        const ScalesOf s = pair_scales(set.materials[a], set.materials[b], in, 0.0);
        const auto c = Model::constants(set.pair(a, b), laws, reaches, 0.0);
        pairs.push_back({c, s.smallest});
        pairs.push_back({c, s.unequal});
      }
      for (std::size_t w = in.floor ? 0 : 1; w < set.wall_count(); ++w) {
        const ScalesOf s = pair_scales(set.materials[a], set.materials[a], in, 0.0);
        walls.push_back({Model::constants(set.pair(a, set.wall(w)), laws, reaches, 0.0), s.wall});
      }
    }
    // The attraction adds the speed gained falling from the cut-off to
    // h_min: on a wall where there is one, else between two spheres.
    double capture_speed = 0.0;
    for (const Pair& p : walls.empty() ? pairs : walls)
      capture_speed =
          std::max(capture_speed, Model::Cohesion::capture_speed(p.c.cohesion, p.scale));
    r.impact_speed = std::max(in.impact_speed + capture_speed, 1e-3);
    for (std::vector<Pair>* list : {&pairs, &walls}) {
      for (Pair& p : *list) {
        p.scale.impact_speed = r.impact_speed;
        Model::Normal::time_scales(p.c.normal, p.scale, r.scales);
      }
    }
    // The attraction's stiffest well is the smallest pair's.
    for (std::size_t k = 0; k < pairs.size(); k += 2)
      Model::Cohesion::time_scales(pairs[k].c.cohesion, pairs[k].scale, r.scales);
  });

  // The shortest of each kind.
  laws::TimeScales shortest;
  for (const laws::TimeScale& s : r.scales) {
    auto same = std::find_if(shortest.begin(), shortest.end(),
                             [&](const laws::TimeScale& t) { return t.what == s.what; });
    if (same == shortest.end()) {
      shortest.push_back(s);
    } else if (s.period < same->period) {
      *same = s;
    }
  }
  r.scales = shortest;
  const double by_rayleigh = kRayleighFraction * r.rayleigh_time;
  r.safe_dt = by_rayleigh;
  r.limited_by = "Rayleigh time";
  std::string lines =
      fmt::format("  Rayleigh time of the smallest sphere   {:.4g} s  -> 0.2 x = {:.4g} s\n",
                  r.rayleigh_time, by_rayleigh);
  for (const laws::TimeScale& s : r.scales) {
    const double by = s.period / s.steps;
    lines += fmt::format("  {:<38} {:.4g} s  -> 1/{:g} = {:.4g} s\n",
                         s.what == "Hertz collision time"
                             ? fmt::format("shortest Hertz collision at {:.3g} m/s", r.impact_speed)
                             : std::string(s.what),
                         s.period, s.steps, by);
    if (by < r.safe_dt) {
      r.safe_dt = by;
      r.limited_by = s.what;
    }
  }
  r.explanation =
      lines + fmt::format("  safe time step                         {:.4g} s  (set by the {})",
                          r.safe_dt, r.limited_by);
  return r;
}

double auto_vdw_cutoff(double hamaker, double h_min, double r_max, bool floor_vdw,
                       double reference_force, double fraction) {
  const double target = fraction * reference_force;
  auto force = [&](double h) {
    return floor_vdw ? laws::hamaker_sphere_plane(hamaker, r_max, h)
                     : laws::hamaker_sphere_sphere(hamaker, r_max, r_max, h);
  };
  double lo = h_min, hi = h_min;
  if (force(lo) <= target) return 2.0 * h_min;  // weak adhesion: minimal range
  while (force(hi) > target) hi *= 2.0;
  for (int it = 0; it < 100; ++it) {  // bisection on the monotone force
    const double mid = 0.5 * (lo + hi);
    (force(mid) > target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace finepack
