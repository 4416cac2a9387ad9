#include "run/run_summary.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <span>

#include "config/param_table.hpp"
#include "core/build_info.hpp"
#include "parallel/comm.hpp"
#include "run/memory_probe.hpp"

namespace finepack {

nlohmann::json run_summary(const CaseConfig& config, const PreparedCase& prep,
                           const Simulation& sim, const Energy& e, double wall, bool settled,
                           bool resumed, std::size_t memory_stepping, std::size_t snapshots,
                           const PourState& pour) {
  nlohmann::json s;
  const BuildInfo& build = build_info();
  s["build"] = {{"version", build.version}, {"commit", build.commit}, {"type", build.build_type}};
  s["steps"] = sim.steps();
  s["dt"] = sim.dt();
  s["safe_dt"] = prep.time_step.safe_dt;
  s["simulated_time"] = sim.time();
  s["wall_time_s"] = wall;
  s["particle_steps_per_s"] =
      wall > 0.0 ? static_cast<double>(sim.particles().size()) * sim.steps() / wall : 0.0;
  s["kinetic_energy"] = e.kinetic();
  s["settled"] = settled;
  s["resumed"] = resumed;
  s["contacts"] = sim.last_stats().contacts;
  s["floor_contacts"] = sim.last_stats().floor_contacts;
  s["wall_contacts"] = sim.last_stats().wall_contacts;
  s["damping_clamped_contacts"] = sim.last_stats().clamped;
  s["sliding_contacts"] = sim.last_stats().sliding;
  s["neighbor_rebuilds"] = sim.rebuilds();
  s["history_lost"] = sim.history_lost();
  s["vdw_cutoff_m"] = sim.force_settings().reaches.cutoff;
  s["size_distribution"] = prep.size_description;
  s["threads"] = omp_get_max_threads();
  s["peak_memory_stepping_bytes"] = memory_stepping;
  s["vtu_snapshots"] = snapshots;
  if (sim.domain().has_exits()) {
    s["outflow"] = {{"count", sim.outflow_count()}, {"mass_kg", sim.outflow_mass()}};
  }
  if (prep.pour) {
    s["pour"] = {{"placed", pour.next},
                 {"planned", prep.pour->radius.size()},
                 {"mass_kg", pour.mass_in},
                 {"batches", pour.batches}};
  }
  s["config"] = config_to_json(config);
  s["units"] = {
      {"box_lengths", "m"},
      {"dt", "s"},
      {"simulated_time", "s"},
      {"wall_time_s", "s"},
      {"kinetic_energy", "J"},
      {"particle_steps_per_s", "1/s"},
      {"porosity", "-"},
      {"peak_memory_stepping_bytes", "B"},
      {"porosity_below_surface", "-"},
      {"surface_height_m", "m"},
      {"bed_depth_small_diameters", "-"},
      {"coordination_number", "-"},
      {"coordination_volume_weighted", "-"},
      {"coordination_by_species", "diameter_m in m; counts and neighbours per sphere -"},
      {"vdw_cutoff_m", "m"},
      {"outflow", "count -; mass_kg in kg"},
      {"processes",
       "exchange_s, wait_s in s; copy_bytes_per_step, resident_bytes, peak_memory_bytes in "
       "B; imbalance -"}};
  return s;
}

nlohmann::json share_costs(const parallel::Partition& share, double wall) {
  parallel::ShareCost mine = share.cost();
  mine.resident_bytes = resident_bytes();
  mine.peak_bytes = peak_resident_bytes();
  const parallel::Packets all =
      parallel::gather_to_root(std::span(reinterpret_cast<const std::byte*>(&mine), sizeof mine));
  if (!parallel::is_root()) return nullptr;
  nlohmann::json per = nlohmann::json::array();
  double work_max = 0.0, work_sum = 0.0;
  for (const auto& packet : all) {
    parallel::ShareCost c;
    std::memcpy(&c, packet.data(), sizeof c);
    const double work = std::max(0.0, wall - c.exchange_s - c.wait_s);
    work_max = std::max(work_max, work);
    work_sum += work;
    per.push_back({{"particles", c.owned},
                   {"copies", c.copies},
                   {"exchange_s", c.exchange_s},
                   {"wait_s", c.wait_s},
                   {"copy_bytes_per_step", c.bytes_per_step},
                   {"resident_bytes", c.resident_bytes},
                   {"peak_memory_bytes", c.peak_bytes}});
  }
  const double mean = work_sum / static_cast<double>(all.size());
  return {{"count", all.size()},
          {"layout", {share.layout().px, share.layout().py}},
          {"imbalance", mean > 0.0 ? work_max / mean : 1.0},
          {"per_process", per}};
}

}  // namespace finepack
