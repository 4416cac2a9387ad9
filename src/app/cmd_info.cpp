#include <fmt/format.h>

#include <cmath>

#include "app/commands.hpp"
#include "setup/case_info.hpp"

namespace finepack {
namespace {

// A Bond number, infinite without gravity.
double bond(const nlohmann::json& b) { return b.is_null() ? INFINITY : b.get<double>(); }

}  // namespace

int command_info(const InfoArgs& args) {
  const nlohmann::json info = case_info(load_case(args.case_file, parse_overrides(args.overrides)));
  fmt::print("case {} ({})\n", info["name"].get<std::string>(), info["source"].get<std::string>());
  fmt::print("particles: {} ({})\n", info["particles"].get<std::size_t>(),
             info["size_distribution"].get<std::string>());
  const std::string x = info["sides"][0], y = info["sides"][1];
  fmt::print("box: {:.5g} x {:.5g} m, {}, floor {}\n", info["box_m"][0].get<double>(),
             info["box_m"][1].get<double>(),
             x == y ? fmt::format("{} in x and y", x) : fmt::format("{} in x, {} in y", x, y),
             info["floor"].get<bool>() ? "at z = 0" : "off");
  if (info.contains("pour")) {
    const nlohmann::json& p = info["pour"];
    fmt::print("pour: {} spheres from {:g} to {:g} s, a batch every {:g} s, into {:.4g} m^3\n",
               p["spheres"].get<std::size_t>(), p["start_s"].get<double>(),
               p["stop_s"].get<double>(), p["interval_s"].get<double>(),
               p["region_m3"].get<double>());
  }
  for (const nlohmann::json& w : info["walls"]) {
    fmt::print(
        "wall '{}': {}{}{}{}\n", w["name"].get<std::string>(), w["shape"].get<std::string>(),
        w["moves"].get<bool>() ? ", moving" : "",
        w.contains("servo_target_N")
            ? fmt::format(", a servo holding {:.4g} N", w["servo_target_N"].get<double>())
            : "",
        w["material"].get<std::string>().empty() ? "" : ", of " + w["material"].get<std::string>());
  }
  for (const nlohmann::json& e : info["events"])
    fmt::print("event at {:.6g} s: {}\n", e["time_s"].get<double>(), e["set"].get<std::string>());
  fmt::print("sizes (Bond number = {} over weight; pair of equal spheres / sphere on floor):\n",
             info["bond_adhesion"].get<std::string>());
  for (const nlohmann::json& s : info["sizes"]) {
    fmt::print("  {:>10} = {:8.3f} um  mass {:.4e} kg  weight {:.4e} N  Bo {:.4g} / {:.4g}\n",
               s["label"].get<std::string>(), 1e6 * s["diameter_m"].get<double>(),
               s["mass_kg"].get<double>(), s["weight_N"].get<double>(), bond(s["bond_pair"]),
               bond(s["bond_floor"]));
  }
  if (info.contains("vdw_cutoff_m")) {
    fmt::print("vdW cut-off: {:.4g} m ({})\n", info["vdw_cutoff_m"].get<double>(),
               info["vdw_cutoff_automatic"].get<bool>()
                   ? "auto: force below 1e-3 of the smallest weight"
                   : "set");
  }
  fmt::print("normal law: {}", info["normal_law"].get<std::string>());
  if (info.contains("work_of_adhesion_J_m2"))
    fmt::print(", work of adhesion {:.4g} J/m^2", info["work_of_adhesion_J_m2"].get<double>());
  if (info.contains("normal_reach_m")) {
    fmt::print("; contacts hold down to an overlap of -{:.4g} m (the largest)",
               info["normal_reach_m"].get<double>());
  }
  fmt::print("\n");
  const nlohmann::json& skin = info["skin"];
  if (skin["automatic"].get<bool>()) {
    fmt::print(
        "neighbour skin: automatic, {:.4g} to {:.4g} m, chosen at each rebuild from the fastest "
        "particle\n",
        skin["min_m"].get<double>(), skin["max_m"].get<double>());
  } else {
    fmt::print("neighbour skin: {:.4g} m\n", skin["max_m"].get<double>());
  }
  const nlohmann::json& ts = info["time_step"];
  fmt::print("time step:\n{}\n", ts["explanation"].get<std::string>());
  fmt::print("  used: {:.4g} s{}\n", ts["dt_s"].get<double>(),
             ts["above_safe"].get<bool>()
                 ? (ts["forced"].get<bool>() ? "  (ABOVE the safe step; forced)"
                                             : "  (ABOVE the safe step: `run` will refuse it)")
                 : "");
  const nlohmann::json& run = info["run"];
  fmt::print(
      "run: {:.4g} s simulated = {:.4g} steps = {:.4g} particle-steps; about {:.0f} s of wall "
      "time at {:.2g} particle-steps/s (less if it settles early)\n",
      run["end_time_s"].get<double>(), run["steps"].get<double>(),
      run["particle_steps"].get<double>(), run["wall_estimate_s"].get<double>(),
      run["reference_particle_steps_per_s"].get<double>());
  return 0;
}

}  // namespace finepack
