#include "setup/case_info.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "config/read_events.hpp"
#include "laws/hamaker.hpp"
#include "model/parts.hpp"
#include "setup/case_setup.hpp"

namespace finepack {
namespace {

// The adhesion the Bond number compares with the weight (N), for
// effective radius r_eff: an adhesive normal law's pull-off force, else
// Hamaker's attraction at contact (whether or not forces.vdw is on: the
// powder's Bond number).
double adhesion_at_contact(const ForceSettings& f, double r_eff) {
  const laws::MaterialPair pair = f.materials.pair(0, 0);
  return model::NormalParts::visit(f.laws.normal_law, [&]<class N>() {
    if constexpr (N::kAdhesive) {
      return N::pull_off(N::constants(pair, f.laws), r_eff);
    } else {
      return laws::Hamaker::contact_force(laws::Hamaker::constants(pair, f.reaches.cutoff), r_eff);
    }
  });
}

// The name of the adhesion adhesion_at_contact gives.
std::string adhesion_name(const ForceSettings& f) {
  return model::NormalParts::visit(f.laws.normal_law, [&]<class N>() -> std::string {
    if constexpr (N::kAdhesive) {
      std::string name(N::kName);
      for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      return name + " pull-off force";
    } else {
      return "vdW at contact";
    }
  });
}

// Each distinct size (smallest, mean, largest) with its mass, weight and
// Bond numbers (adhesion over weight: a pair of equal spheres, R* = R/2,
// and a sphere on the floor, R* = R; null without gravity).
nlohmann::json sizes(const PreparedCase& prep, const CaseConfig& c) {
  std::vector<std::pair<const char*, double>> radii{
      {prep.monosized ? "d" : "smallest d", prep.r_min}};
  if (!prep.monosized) {
    double mean = 0.0;
    for (double r : prep.particles.radius) mean += r;
    radii.emplace_back("mean d", mean / static_cast<double>(prep.particles.size()));
    radii.emplace_back("largest d", prep.r_max);
  }
  const double g = c.laws.gravity ? c.domain.gravity : 0.0;
  auto adhesion = [&](double r_eff) { return adhesion_at_contact(prep.forces, r_eff); };
  nlohmann::json out = nlohmann::json::array();
  std::set<double> shown;
  for (const auto& [label, r] : radii) {
    if (!shown.insert(r).second) continue;
    const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * c.material.density;
    const double weight = m * g;
    auto bond = [weight](double force) {
      return weight > 0.0 ? nlohmann::json(force / weight) : nlohmann::json(nullptr);
    };
    out.push_back({{"label", label},
                   {"diameter_m", 2.0 * r},
                   {"mass_kg", m},
                   {"weight_N", weight},
                   {"bond_pair", bond(adhesion(0.5 * r))},
                   {"bond_floor", bond(adhesion(r))}});
  }
  return out;
}

}  // namespace

nlohmann::json case_info(const CaseConfig& c) {
  CaseConfig relaxed = c;
  relaxed.run.force_dt = true;  // report an unsafe dt instead of refusing
  const PreparedCase prep = prepare_case(relaxed);
  const std::size_t n = prep.particles.size();
  nlohmann::json info;
  info["name"] = c.name;
  info["source"] = c.source;
  info["particles"] = n;
  info["size_distribution"] = prep.size_description;
  info["box_m"] = {prep.domain.lx, prep.domain.ly};
  info["floor"] = prep.domain.floor;
  info["sides"] = {c.domain.x, c.domain.y};  // x and y: "periodic" or "open"
  if (prep.pour) {
    info["pour"] = {{"spheres", prep.pour->radius.size()},
                    {"start_s", prep.pour->start},
                    {"stop_s", prep.pour->stop},
                    {"interval_s", prep.pour->interval},
                    {"region_m3", prep.pour->region.volume()}};
  }
  // The walls, each in one line: its shape, size and motion.
  info["walls"] = nlohmann::json::array();
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const Wall& wall = prep.forces.walls[w];
    std::string what;
    if (wall.mesh) {
      const Vec3 lo = wall.mesh->lower(), hi = wall.mesh->upper();
      what = fmt::format(
          "mesh of {} triangles ({}), within [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x "
          "[{:.4g}, {:.4g}] m",
          wall.mesh->triangles(), c.walls[w].mesh.file, lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
    } else if (wall.shape == WallShape::kRevolution) {
      what = fmt::format(
          "{} of radius {:.4g}{} m, length {:.4g} m",
          wall.radius == wall.end_radius ? "cylinder" : "cone", wall.radius,
          wall.radius == wall.end_radius ? "" : fmt::format(" to {:.4g}", wall.end_radius),
          wall.length);
    } else if (wall.size[0] > 0.0) {
      what = fmt::format("plate of {:.4g} x {:.4g} m", wall.size[0], wall.size[1]);
    } else {
      what = wall.radius > 0.0 ? fmt::format("disk of radius {:.4g} m", wall.radius) : "plane";
    }
    nlohmann::json entry = {{"name", wall.name},
                            {"shape", what},
                            {"moves", wall.motion.moves()},
                            {"material", c.walls[w].material}};
    if (wall.motion.servo.on()) entry["servo_target_N"] = wall.motion.servo.target_force;
    info["walls"].push_back(entry);
  }
  // The live edits of its [[events]], in order: the time and the keys set.
  info["events"] = nlohmann::json::array();
  for (const nlohmann::json& e : events_to_json(c.events)) {
    std::string set;  // JSON's numbers: the shortest text that reads back alike
    for (const auto& [key, value] : e["set"].items())
      set += (set.empty() ? "" : ", ") + key + " = " + value.dump();
    info["events"].push_back({{"time_s", e["time"]}, {"set", set}});
  }
  info["bond_adhesion"] = adhesion_name(prep.forces);
  info["sizes"] = sizes(prep, c);
  if (c.laws.vdw) {
    info["vdw_cutoff_m"] = prep.forces.reaches.cutoff;
    info["vdw_cutoff_automatic"] = !c.vdw_cutoff;
  }
  info["normal_law"] = c.laws.normal_law;
  if (prep.forces.reaches.normal > 0.0) info["normal_reach_m"] = prep.forces.reaches.normal;
  model::NormalParts::visit(c.laws.normal_law, [&]<class N>() {
    if constexpr (N::kAdhesive) info["work_of_adhesion_J_m2"] = c.material.work_of_adhesion;
  });
  const SkinPolicy& skin = prep.neighbor.skin;
  info["skin"] = {
      {"automatic", skin.automatic}, {"min_m", skin.min_skin}, {"max_m", skin.max_skin}};
  const double dt = prep.forces.dt;
  info["time_step"] = {{"explanation", prep.time_step.explanation},
                       {"safe_dt_s", prep.time_step.safe_dt},
                       {"limited_by", prep.time_step.limited_by},
                       {"dt_s", dt},
                       {"forced", c.run.force_dt},
                       {"above_safe", dt > prep.time_step.safe_dt}};
  const double steps = std::ceil(c.run.end_time / dt);
  const double cost = steps * static_cast<double>(n);
  info["run"] = {{"end_time_s", c.run.end_time},
                 {"steps", steps},
                 {"particle_steps", cost},
                 {"wall_estimate_s", cost / kReferenceParticleStepsPerSecond},
                 {"reference_particle_steps_per_s", kReferenceParticleStepsPerSecond}};
  return info;
}

}  // namespace finepack
