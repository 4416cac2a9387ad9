#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "app/commands.hpp"
#include "laws/hamaker.hpp"
#include "laws/jkr.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

// Rough throughput of the engine on a 2-core machine, for the cost estimate
// only (docs/PERFORMANCE.md has the measured numbers).
constexpr double kReferenceParticleStepsPerSecond = 1.0e7;

void print_sizes(const PreparedCase& prep, const CaseConfig& c) {
  std::set<double> shown;
  std::vector<std::pair<const char*, double>> radii{
      {prep.monosized ? "d" : "smallest d", prep.r_min}};
  if (!prep.monosized) {
    double mean = 0.0;
    for (double r : prep.particles.radius) mean += r;
    radii.emplace_back("mean d", mean / static_cast<double>(prep.particles.size()));
    radii.emplace_back("largest d", prep.r_max);
  }
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;
  const bool jkr = c.laws.normal_law == NormalLaw::kJkr;
  fmt::print("sizes (Bond number = {} over weight; pair of equal spheres / sphere on floor):\n",
             jkr ? "JKR pull-off force" : "vdW at contact");
  for (const auto& [label, r] : radii) {
    if (!shown.insert(r).second) continue;
    const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * c.material.density;
    // Adhesion of a pair (R* = R/2) and of a sphere on the floor (R* = R).
    auto adhesion = [&](double r_eff) {
      return jkr ? laws::jkr_pull_off_force(r_eff, c.material.work_of_adhesion)
                 : laws::hamaker_force_near_contact(c.material.hamaker, r_eff,
                                                    c.material.min_separation);
    };
    const double pair = adhesion(0.5 * r), wall = adhesion(r);
    const double weight = m * g;
    fmt::print("  {:>10} = {:8.3f} um  mass {:.4e} kg  weight {:.4e} N  Bo {:.4g} / {:.4g}\n",
               label, 2e6 * r, m, weight, weight > 0 ? pair / weight : INFINITY,
               weight > 0 ? wall / weight : INFINITY);
  }
}

}  // namespace

int command_info(const InfoArgs& args) {
  const CaseConfig c = load_case(args.case_file, parse_overrides(args.overrides));
  CaseConfig relaxed = c;
  relaxed.run.force_dt = true;  // report an unsafe dt instead of refusing
  const PreparedCase prep = prepare_case(relaxed);
  const std::size_t n = prep.particles.size();
  fmt::print("case {} ({})\n", c.name, c.source);
  fmt::print("particles: {} ({})\n", n, prep.size_description);
  fmt::print("box: {:.5g} x {:.5g} m periodic, floor {}\n", prep.domain.lx, prep.domain.ly,
             prep.domain.floor ? "at z = 0" : "off");
  print_sizes(prep, c);
  if (c.laws.vdw) {
    fmt::print("vdW cut-off: {:.4g} m ({})\n", prep.forces.material.vdw_cutoff,
               c.vdw_cutoff ? "set" : "auto: force below 1e-3 of the smallest weight");
  }
  if (c.laws.normal_law == NormalLaw::kJkr) {
    fmt::print(
        "JKR: work of adhesion {:.4g} J/m^2; contacts hold down to an overlap of -{:.4g} m (the "
        "largest)\n",
        c.material.work_of_adhesion, prep.forces.material.jkr_reach);
  }
  const SkinPolicy& skin = prep.neighbor.skin;
  if (skin.automatic) {
    fmt::print(
        "neighbour skin: automatic, {:.4g} to {:.4g} m, chosen at each rebuild from the fastest "
        "particle\n",
        skin.min_skin, skin.max_skin);
  } else {
    fmt::print("neighbour skin: {:.4g} m\n", skin.max_skin);
  }
  fmt::print("time step:\n{}\n", prep.time_step.explanation);
  const double dt = prep.forces.dt;
  fmt::print("  used: {:.4g} s{}\n", dt,
             dt > prep.time_step.safe_dt
                 ? (c.run.force_dt ? "  (ABOVE the safe step; forced)"
                                   : "  (ABOVE the safe step: `run` will refuse it)")
                 : "");
  const double steps = std::ceil(c.run.end_time / dt);
  const double cost = steps * static_cast<double>(n);
  fmt::print(
      "run: {:.4g} s simulated = {:.4g} steps = {:.4g} particle-steps; about {:.0f} s of wall "
      "time at {:.2g} particle-steps/s (less if it settles early)\n",
      c.run.end_time, steps, cost, cost / kReferenceParticleStepsPerSecond,
      kReferenceParticleStepsPerSecond);
  return 0;
}

}  // namespace finepack
