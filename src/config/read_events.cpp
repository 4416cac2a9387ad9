#include "config/read_events.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "config/config_error.hpp"
#include "config/param_table.hpp"

namespace finepack {
namespace {

// A value as the TOML text of an override (a string quoted, an array or an
// inline table as written).
std::string toml_text(const toml::node& n) {
  std::ostringstream out;
  n.visit([&out](const auto& v) { out << v; });
  return out.str();
}

// The leaves of `set`, dotted: { material = { friction = 0.5 } } and
// { "material.friction" = 0.5 } are the same key.
void flatten(const toml::table& t, const std::string& prefix, EventEntry& e) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table(); sub && !find_param(key)) {
      flatten(*sub, key, e);
    } else {
      e.set.emplace_back(key, toml_text(node));
    }
  }
}

// A TOML value as JSON (the values an event sets: booleans, numbers,
// strings and arrays of them).
nlohmann::json to_json(const toml::node& n) {
  if (const toml::array* a = n.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const toml::node& v : *a) out.push_back(to_json(v));
    return out;
  }
  if (const toml::table* t = n.as_table()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : *t) out[std::string(k.str())] = to_json(v);
    return out;
  }
  if (auto b = n.value_exact<bool>()) return *b;
  if (auto i = n.value_exact<std::int64_t>()) return *i;
  if (auto d = n.value_exact<double>()) return *d;
  if (auto s = n.value_exact<std::string>()) return *s;
  throw ConfigError("an event's value must be a bool, number, string or array");
}

}  // namespace

void read_events(const toml::node& node, const std::string& origin, CaseConfig& config) {
  for (const toml::node& entry : array_of_tables(node, origin, "events", "event")) {
    const toml::table& t = *entry.as_table();
    EventEntry e;
    e.where = where(origin, entry);
    auto fail = [&](const std::string& why) {
      throw ConfigError(fmt::format("{}: [[events]] entry: {}", e.where, why));
    };
    for (const auto& [k, v] : t) {
      if (k.str() != "time" && k.str() != "set")
        fail(fmt::format("unknown key '{}'; an event has 'time' (s) and 'set' (a table of keys)",
                         k.str()));
    }
    const std::optional<double> time = t["time"].value<double>();
    if (!time || !std::isfinite(*time) || *time < 0.0)
      fail("'time' must be a number of seconds, >= 0");
    e.time = *time;
    const toml::table* set = t["set"].as_table();
    if (!set || set->empty())
      fail(
          "'set' must be a table of the keys to change, e.g. set = { \"forces.gravity\" = false }");
    flatten(*set, "", e);
    config.events.push_back(std::move(e));
  }
  // Applied in order of time; events of one time in the order written.
  std::stable_sort(config.events.begin(), config.events.end(),
                   [](const EventEntry& a, const EventEntry& b) { return a.time < b.time; });
}

nlohmann::json events_to_json(const std::vector<EventEntry>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const EventEntry& e : events) {
    nlohmann::json set = nlohmann::json::object();
    for (const auto& [key, text] : e.set) set[key] = to_json(*toml::parse("v = " + text).get("v"));
    out.push_back({{"time", e.time}, {"set", set}});
  }
  return out;
}

}  // namespace finepack
