#include "config/load_case.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "config/config_error.hpp"
#include "config/live_edit.hpp"
#include "config/param_table.hpp"
#include "config/read_events.hpp"
#include "config/read_walls.hpp"
#include "files/whole_file.hpp"
#include "model/contact_model.hpp"

namespace finepack {
namespace {

// The [[materials]] entries (docs/CONFIG.md, "Several materials").
void read_materials(const toml::node& node, const std::string& origin, CaseConfig& config) {
  const toml::array& entries = array_of_tables(node, origin, "materials", "material");
  std::vector<std::string> allowed;  // the constants first: of equals, a constant is suggested
  for (const laws::MaterialKey& k : all_material_keys()) allowed.emplace_back(k.key);
  for (const char* own : {"name", "fraction", "particles"}) allowed.emplace_back(own);
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const toml::table& t = *entries.get(e)->as_table();
    MaterialEntry m;
    m.where = where(origin, t);
    const auto fail = [&](const toml::node& at, const std::string& what) {
      throw ConfigError(fmt::format("{}: materials[{}]{}: {}", where(origin, at), e,
                                    m.name.empty() ? "" : " '" + m.name + "'", what));
    };
    if (const auto name = t["name"].value<std::string>(); name && t["name"].is_string()) {
      m.name = *name;
    }
    for (const auto& [k, value] : t) {
      const std::string key(k.str());
      if (key == "name") {
        if (!value.is_string() || m.name.empty()) fail(value, "'name' must be a non-empty string");
      } else if (key == "fraction") {
        try {
          m.fraction = read_number(value, laws::Bound::kNonNegative);
        } catch (const ConfigError& err) {
          fail(value, fmt::format("'fraction' {}", err.what()));
        }
      } else if (key == "particles") {
        const toml::table* sizes = value.as_table();
        if (!sizes) fail(value, "'particles' must be a table ([materials.particles])");
        CaseConfig own;
        for (const auto& [sk, sv] : *sizes) {
          const std::string full = "particles." + std::string(sk.str());
          const ParamSpec* spec = find_param(full);
          if (!spec) {
            fail(sv, fmt::format("unknown key 'particles.{}'; did you mean '{}'?", sk.str(),
                                 nearest_param(full)));
          }
          try {
            spec->read(own, sv);
          } catch (const ConfigError& err) {
            fail(sv, fmt::format("'{}' {}", full, err.what()));
          }
        }
        m.particles = own.particles;
      } else {
        const auto& keys = all_material_keys();
        const auto spec = std::find_if(keys.begin(), keys.end(),
                                       [&](const laws::MaterialKey& mk) { return mk.key == key; });
        if (spec == keys.end()) {
          fail(value, fmt::format("unknown key '{}'; did you mean '{}'?", key,
                                  nearest_name(key, allowed)));
        }
        try {
          read_material_key(*spec, m.constants, value);
        } catch (const ConfigError& err) {
          fail(value, fmt::format("'{}' {}", key, err.what()));
        }
        m.keys.push_back(key);
      }
    }
    if (m.name.empty()) fail(t, "every material needs a 'name'");
    for (const MaterialEntry& other : config.materials) {
      if (other.name == m.name) fail(t, fmt::format("a second material named '{}'", m.name));
    }
    config.materials.push_back(std::move(m));
  }
}

// The [[material_pairs]] entries: `materials = ["a", "b"]` and what the
// mixing rules would otherwise give the pair.
void read_material_pairs(const toml::node& node, const std::string& origin, CaseConfig& config) {
  const toml::array& entries = array_of_tables(node, origin, "material_pairs", "pair");
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const toml::table& t = *entries.get(e)->as_table();
    MaterialPairEntry pair;
    pair.where = where(origin, t);
    const auto fail = [&](const toml::node& at, const std::string& what) {
      throw ConfigError(fmt::format("{}: material_pairs[{}]: {}", where(origin, at), e, what));
    };
    for (const auto& [k, value] : t) {
      const std::string key(k.str());
      if (key == "materials") {
        const toml::array* names = value.as_array();
        if (!names || names->size() != 2 || !names->get(0)->is_string() ||
            !names->get(1)->is_string())
          fail(value, "'materials' must name two materials, [\"a\", \"b\"]");
        pair.first = *names->get(0)->value<std::string>();
        pair.second = *names->get(1)->value<std::string>();
        continue;
      }
      std::optional<double>* slot = key == "friction"           ? &pair.values.friction
                                    : key == "rolling_friction" ? &pair.values.rolling_friction
                                    : key == "damping"          ? &pair.values.damping
                                                                : nullptr;
      if (!slot) {
        fail(value, fmt::format("unknown key '{}'; a pair sets 'materials' and any of 'friction', "
                                "'rolling_friction', 'damping'",
                                key));
      }
      try {
        *slot = read_number(value, laws::Bound::kNonNegative);
      } catch (const ConfigError& err) {
        fail(value, fmt::format("'{}' {}", key, err.what()));
      }
    }
    if (pair.first.empty()) fail(t, "a pair needs 'materials = [\"a\", \"b\"]'");
    config.material_pairs.push_back(std::move(pair));
  }
}

// Applies every leaf of the table, recursing into sub-tables.
void apply_table(const toml::table& table, const std::string& prefix, const std::string& origin,
                 CaseConfig& config) {
  for (const auto& [k, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (key == "materials") {
      read_materials(node, origin, config);
      continue;
    }
    if (key == "material_pairs") {
      read_material_pairs(node, origin, config);
      continue;
    }
    if (key == "walls") {
      read_walls(node, origin, config);
      continue;
    }
    if (key == "events") {
      read_events(node, origin, config);
      continue;
    }
    if (const toml::table* sub = node.as_table(); sub && !find_param(key)) {
      apply_table(*sub, key, origin, config);
      continue;
    }
    const ParamSpec* spec = find_param(key);
    if (!spec) {
      throw ConfigError(fmt::format(
          "{}: unknown key '{}'; did you mean '{}'? (`finepack params` lists every key)",
          where(origin, node), key, nearest_param(key)));
    }
    try {
      spec->read(config, node);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: '{}' {}", where(origin, node), key, e.what()));
    }
  }
}

// `materials.NAME.KEY = value`: the key of the [[materials]] entry NAME.
void insert_material_override(toml::table& root, const Override& o) {
  const std::string_view rest =
      std::string_view(o.key).substr(std::string_view("materials.").size());
  const std::size_t dot = rest.rfind('.');
  if (dot == std::string_view::npos || dot == 0) {
    throw ConfigError(
        fmt::format("{}: '{}': a material's key is materials.NAME.KEY", o.origin, o.key));
  }
  const std::string name(rest.substr(0, dot)), key(rest.substr(dot + 1));
  toml::array* entries = root["materials"].as_array();
  if (entries) {
    for (toml::node& e : *entries) {
      toml::table* t = e.as_table();
      if (!t || (*t)["name"].value<std::string>() != name) continue;
      toml::table value_table;
      try {
        value_table = toml::parse("v = " + o.value);
      } catch (const toml::parse_error&) {
        value_table = toml::table{{"v", o.value}};
      }
      t->insert_or_assign(key, *value_table.get("v"));
      return;
    }
  }
  throw ConfigError(
      fmt::format("{}: '{}': the case has no material named '{}'", o.origin, o.key, name));
}

void insert_override(toml::table& root, const Override& o) {
  if (o.key.starts_with("materials.")) {
    insert_material_override(root, o);
    return;
  }
  // `walls = [{...}, ...]`: the case's [[walls]], replaced.
  if (!find_param(o.key) && o.key != "walls") {
    throw ConfigError(fmt::format("{}: unknown key '{}'; did you mean '{}'?", o.origin, o.key,
                                  nearest_param(o.key)));
  }
  toml::table value_table;
  try {
    value_table = toml::parse("v = " + o.value);
  } catch (const toml::parse_error&) {
    value_table = toml::table{{"v", o.value}};  // a bare word: a string
  }
  toml::table* t = &root;
  std::string_view rest = o.key;
  for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
    const std::string part(rest.substr(0, dot));
    if (!t->contains(part) || !(*t)[part].is_table()) t->insert_or_assign(part, toml::table{});
    t = (*t)[part].as_table();
    rest.remove_prefix(dot + 1);
  }
  t->insert_or_assign(std::string(rest), *value_table.get("v"));
}

// Several materials: names that exist, constants the chosen parts read,
// fractions that add up.
void check_materials(const CaseConfig& c, const std::string& origin) {
  const auto named = [&](const std::string& name) {
    return std::any_of(c.materials.begin(), c.materials.end(),
                       [&](const MaterialEntry& m) { return m.name == name; });
  };
  if (c.materials.empty()) {
    if (!c.material_pairs.empty()) {
      throw ConfigError(fmt::format("{}: [[material_pairs]] needs [[materials]] to name",
                                    c.material_pairs[0].where));
    }
    if (!c.domain.floor_material.empty()) {
      throw ConfigError(fmt::format(
          "{}: 'domain.floor_material' = \"{}\" names no material: define it in [[materials]]",
          origin, c.domain.floor_material));
    }
    for (const WallEntry& w : c.walls) {
      if (!w.material.empty()) {
        throw ConfigError(fmt::format(
            "{}: wall '{}': material \"{}\" names no material: define it in [[materials]]", w.where,
            w.wall.name, w.material));
      }
    }
    return;
  }
  if (!c.material_keys.empty()) {
    throw ConfigError(fmt::format(
        "{}: [material] ('material.{}') and [[materials]] cannot be used together: give each "
        "[[materials]] entry its own constants",
        origin, c.material_keys.front()));
  }
  for (const MaterialPairEntry& p : c.material_pairs) {
    for (const std::string& name : {p.first, p.second}) {
      if (!named(name)) {
        throw ConfigError(fmt::format(
            "{}: material_pairs names '{}', which no [[materials]] entry is", p.where, name));
      }
    }
  }
  for (const WallEntry& w : c.walls) {
    if (!w.material.empty() && !named(w.material)) {
      throw ConfigError(fmt::format("{}: wall '{}': material \"{}\" is no [[materials]] name",
                                    w.where, w.wall.name, w.material));
    }
  }
  if (!c.domain.floor_material.empty() && !named(c.domain.floor_material)) {
    throw ConfigError(fmt::format("{}: 'domain.floor_material' = \"{}\" is no [[materials]] name",
                                  origin, c.domain.floor_material));
  }
  const std::vector<laws::MaterialKey> needed = model::material_keys_read(c.laws);
  for (const MaterialEntry& m : c.materials) {
    for (const laws::MaterialKey& k : needed) {
      if (std::find(m.keys.begin(), m.keys.end(), k.key) != m.keys.end()) continue;
      throw ConfigError(fmt::format(
          "{}: material '{}' does not give '{}' ({}, {}), which the contact model chosen "
          "(forces.normal_law = \"{}\", forces.vdw = {}) reads",
          m.where, m.name, k.key, k.help, k.unit, c.laws.normal_law, c.laws.vdw));
    }
  }
  if (c.insertion.method == "lattice" || c.pour.on()) {
    double sum = 0.0;
    for (const MaterialEntry& m : c.materials) sum += m.fraction > 0.0 ? m.fraction : 0.0;
    const bool one_unset = c.materials.size() == 1 && c.materials[0].fraction < 0.0;
    if (!one_unset && std::fabs(sum - 1.0) > 1e-9) {
      throw ConfigError(fmt::format(
          "{}: the materials' fractions (of the lattice's spheres, by number) add up to {}, "
          "not 1; give each material whose spheres the lattice holds its 'fraction'",
          origin, sum));
    }
  }
}

void check_consistency(const CaseConfig& c, const std::string& origin) {
  auto fail = [&](const std::string& msg) {
    throw ConfigError(fmt::format("{}: {}", origin, msg));
  };
  if (c.neighbor.auto_skin && c.neighbor.min_skin > c.neighbor.skin)
    fail(fmt::format(
        "'neighbor.min_skin' ({}) must not exceed 'neighbor.skin' ({}), the largest automatic skin",
        c.neighbor.min_skin, c.neighbor.skin));
  if (c.insertion.method == "lattice" && c.insertion.cell_factor <= 1.0)
    fail(fmt::format(
        "'insertion.cell_factor' must be > 1 so that lattice neighbours do not overlap, got {}",
        c.insertion.cell_factor));
  if (c.insertion.method == "list") {
    if (c.insertion.file.empty() == c.insertion.inline_csv.empty())
      fail("list insertion needs exactly one of 'insertion.file' and 'insertion.inline_csv'");
    if (c.domain.box.size() != 2) fail("list insertion needs 'domain.box = [lx, ly]' (m)");
  }
  if (c.insertion.method == "none") {
    if (!c.pour.on())
      fail("'insertion.method = \"none\"' starts without spheres: it needs a [pour]");
    if (c.domain.box.size() != 2)
      fail("'insertion.method = \"none\"' needs 'domain.box = [lx, ly]' (m)");
  }
  if (c.vdw_cutoff && *c.vdw_cutoff <= c.material.min_separation)
    fail("'material.vdw_cutoff' must be larger than 'material.min_separation'");
  check_materials(c, origin);
  // A region's keys, PREFIX.region_box or PREFIX.region_cylinder.
  const auto check_region = [&](const char* prefix, const std::vector<double>& box,
                                const std::vector<double>& cyl) {
    if (!box.empty() && !cyl.empty())
      fail(fmt::format("'{0}.region_box' and '{0}.region_cylinder': one region at a time", prefix));
    if (!box.empty() && !(box[3] > box[0] && box[4] > box[1] && box[5] > box[2]))
      fail(fmt::format(
          "'{}.region_box' must be [x0, y0, z0, x1, y1, z1] with x1 > x0, y1 > y0, z1 > z0",
          prefix));
    if (!cyl.empty() && !(cyl[2] > 0.0 && cyl[4] > cyl[3]))
      fail(fmt::format(
          "'{}.region_cylinder' must be [x, y, radius, z0, z1] with radius > 0 and z1 > z0",
          prefix));
  };
  check_region("output", c.output.region_box, c.output.region_cylinder);
  check_region("pour", c.pour.region_box, c.pour.region_cylinder);
  const PourConfig& pour = c.pour;
  if (pour.rate > 0.0 && pour.mass_rate > 0.0)
    fail("'pour.rate' and 'pour.mass_rate': one rate at a time");
  if (pour.on() && pour.region_box.empty() && pour.region_cylinder.empty())
    fail("a pour needs its region: 'pour.region_box' or 'pour.region_cylinder' (m)");
  if (pour.on() && pour.stop && *pour.stop <= pour.start)
    fail(fmt::format("'pour.stop' ({} s) must come after 'pour.start' ({} s)", *pour.stop,
                     pour.start));
  if (c.walls.size() + 1 > kMaxWalls) {
    throw ConfigError(fmt::format("{}: {} [[walls]]; a case has at most {} besides the floor",
                                  c.walls[kMaxWalls - 1].where, c.walls.size(), kMaxWalls - 1));
  }
}

// resolved: a config written by config_to_json, which shows every
// [material] key beside [[materials]] (their defaults, unused).
CaseConfig finish(toml::table root, const std::string& origin,
                  const std::vector<Override>& overrides, bool resolved = false) {
  for (const Override& o : overrides) insert_override(root, o);
  CaseConfig config;
  config.source = origin;
  apply_table(root, "", origin, config);
  if (resolved && !config.materials.empty()) config.material_keys.clear();
  check_consistency(config, origin);
  // A resolved config's events were checked when it was first read.
  if (!resolved) check_events(config);
  return config;
}

// A JSON value as TOML (the arrays of tables of config_to_json).
toml::table json_object_to_toml(const nlohmann::json& j);
toml::array json_array_to_toml(const nlohmann::json& j) {
  toml::array a;
  for (const nlohmann::json& v : j) {
    if (v.is_object()) {
      a.push_back(json_object_to_toml(v));
    } else if (v.is_array()) {
      a.push_back(json_array_to_toml(v));
    } else if (v.is_string()) {
      a.push_back(v.get<std::string>());
    } else if (v.is_boolean()) {
      a.push_back(v.get<bool>());
    } else if (v.is_number_integer()) {
      a.push_back(v.get<std::int64_t>());
    } else {
      a.push_back(v.get<double>());
    }
  }
  return a;
}
toml::table json_object_to_toml(const nlohmann::json& j) {
  toml::table t;
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) {
      t.insert(k, json_object_to_toml(v));
    } else if (v.is_array()) {
      t.insert(k, json_array_to_toml(v));
    } else if (v.is_string()) {
      t.insert(k, v.get<std::string>());
    } else if (v.is_boolean()) {
      t.insert(k, v.get<bool>());
    } else if (v.is_number_integer()) {
      t.insert(k, v.get<std::int64_t>());
    } else {
      t.insert(k, v.get<double>());
    }
  }
  return t;
}

}  // namespace

Override parse_override(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(fmt::format("--set expects key=value, got '{}'", assignment));
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

CaseConfig load_case_text(const std::string& text, const std::string& origin,
                          const std::vector<Override>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        fmt::format("{}:{}: not valid TOML: {}", origin, e.source().begin.line, e.description()));
  }
  return finish(std::move(root), origin, overrides);
}

CaseConfig config_from_json(const std::string& json_text, const std::string& origin,
                            const std::vector<Override>& on_top) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(fmt::format("{}: not valid JSON: {}", origin, e.what()));
  }
  std::vector<Override> overrides;
  toml::table root;
  for (const auto& [key, value] : j.items()) {
    if (key == "materials" || key == "material_pairs" || key == "walls" || key == "events") {
      root.insert(key, json_array_to_toml(value));
    } else {
      overrides.push_back({key, value.dump(), origin});
    }
  }
  overrides.insert(overrides.end(), on_top.begin(), on_top.end());
  return finish(std::move(root), origin, overrides, true);
}

CaseConfig load_case(const std::string& path, const std::vector<Override>& overrides) {
  if (path.empty()) return finish(toml::table{}, "<default case>", overrides);
  std::string text;
  if (!read_whole_file(path, text))
    throw ConfigError(fmt::format("{}: cannot open the case file", path));
  return load_case_text(text, path, overrides);
}

}  // namespace finepack
