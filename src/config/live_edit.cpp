#include "config/live_edit.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string_view>

#include "config/config_error.hpp"
#include "config/param_table.hpp"

namespace finepack {
namespace {

// Why a key of config_to_json cannot change while its case runs (empty:
// it can).
std::string why_fixed(std::string_view key) {
  if (key == "forces.normal_law") return "a contact's history belongs to its normal law";
  if (key == "material.density" || key == "density")
    return "a sphere's mass is set when the sphere is made";
  if (key.starts_with("forces.") || key.starts_with("material.") || key == "domain.gravity" ||
      key == "material_pairs")
    return "";
  if (key.starts_with("particles.") || key.starts_with("insertion.") || key == "particles" ||
      key == "name" || key == "fraction")
    return "the spheres are made at the start";
  if (key.starts_with("domain.")) return "the box, the floor and the outlet are set at the start";
  if (key == "walls") return "the walls are set at the start";
  if (key == "events") return "an edit does not change the case's schedule of events";
  if (key == "materials") return "the materials are named at the start";
  return "the run's time step, schedule, neighbour list and outputs are set at its start";
}

[[noreturn]] void refuse(const std::string& origin, const std::string& key,
                         const std::string& why) {
  throw ConfigError(
      fmt::format("{}: '{}' cannot change while the case runs: {}", origin, key, why));
}

}  // namespace

CaseConfig edited_config(const CaseConfig& now, const std::vector<Override>& set) {
  return config_from_json(config_to_json(now).dump(), now.source, set);
}

void check_live_change(const CaseConfig& now, const CaseConfig& next, const std::string& origin) {
  const nlohmann::json a = config_to_json(now), b = config_to_json(next);
  for (const auto& [key, value] : b.items()) {
    const nlohmann::json before = a.contains(key) ? a[key] : nlohmann::json();
    if (before == value) continue;
    if (key == "materials" && before.is_array() && before.size() == value.size()) {
      // Each entry's constants may change, not what it is.
      for (std::size_t m = 0; m < value.size(); ++m) {
        for (const auto& [k, v] : value[m].items()) {
          const std::string why =
              why_fixed(k == "name" || k == "fraction" || k == "density" || k == "particles"
                            ? k
                            : "material." + k);
          if (!why.empty() && (!before[m].contains(k) || before[m][k] != v))
            refuse(origin, fmt::format("materials.{}.{}", before[m].value("name", ""), k), why);
        }
      }
      continue;
    }
    if (const std::string why = why_fixed(key); !why.empty()) refuse(origin, key, why);
  }
  for (const auto& [key, value] : a.items()) {
    if (b.contains(key)) continue;
    if (const std::string why = why_fixed(key); !why.empty()) refuse(origin, key, why);
  }
}

std::vector<Override> event_overrides(const EventEntry& e) {
  std::vector<Override> set;
  for (const auto& [key, text] : e.set) set.push_back({key, text, e.where});
  return set;
}

void check_events(const CaseConfig& config) {
  CaseConfig now = config;
  for (const EventEntry& e : config.events) {
    CaseConfig next = edited_config(now, event_overrides(e));
    check_live_change(now, next, e.where);
    now = std::move(next);
  }
}

}  // namespace finepack
