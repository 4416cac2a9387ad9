#include "study/study_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "files/whole_file.hpp"
#include "study/override_text.hpp"
#include "study/paper_study.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

std::string text_of(const toml::node& n, const std::string& key, const std::string& origin) {
  const auto* s = n.as_string();
  if (!s) throw ConfigError(fmt::format("{}: '{}' must be a string", where(origin, n), key));
  return s->get();
}

// One swept key and its values, and the label of each value for names.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // override text
  std::vector<std::string> labels;
};

struct Sweep {
  std::vector<SweepAxis> axes;
  std::string name_pattern;  // empty: "<last key part>-<label>" joined by '_'
};

Sweep read_sweep(const toml::table& table, const std::string& origin) {
  Sweep sweep;
  // Nested tables ([sweep.material] ...) give dotted keys, like [set].
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  auto collect = [&](auto&& self, const toml::table& t, const std::string& prefix) -> void {
    for (const auto& [k, node] : t) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const toml::table* sub = node.as_table(); sub && !find_param(key))
        self(self, *sub, key);
      else
        leaves.emplace_back(key, &node);
    }
  };
  collect(collect, table, "");
  for (const auto& [key, node] : leaves) {
    if (key == "name") {
      sweep.name_pattern = text_of(*node, "sweep.name", origin);
      continue;
    }
    if (!find_param(key)) {
      throw ConfigError(fmt::format("{}: sweep: unknown config key '{}'; did you mean '{}'?",
                                    where(origin, *node), key, nearest_param(key)));
    }
    const toml::array* values = node->as_array();
    if (!values || values->empty()) {
      throw ConfigError(
          fmt::format("{}: sweep key '{}' needs a non-empty array of values, e.g. {} = [1, 2]",
                      where(origin, *node), key, key));
    }
    SweepAxis axis;
    axis.key = key;
    for (const toml::node& v : *values) {
      try {
        axis.values.push_back(override_text(v));
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("{}: sweep key '{}': {}", where(origin, v), key, e.what()));
      }
      axis.labels.push_back(value_label(v));
    }
    sweep.axes.push_back(std::move(axis));
  }
  return sweep;
}

std::string sweep_point_name(const Sweep& sweep, const std::vector<std::size_t>& pick,
                             const std::string& origin) {
  if (sweep.name_pattern.empty()) {
    std::string name;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      const std::string& key = sweep.axes[a].key;
      const std::string last = key.substr(key.rfind('.') + 1);
      if (a) name += '_';
      name += last + "-" + sweep.axes[a].labels[pick[a]];
    }
    return name;
  }
  std::string name = sweep.name_pattern;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    const std::string tag = "{" + sweep.axes[a].key + "}";
    for (std::size_t at = name.find(tag); at != std::string::npos; at = name.find(tag))
      name.replace(at, tag.size(), sweep.axes[a].labels[pick[a]]);
  }
  if (name.find('{') != std::string::npos) {
    throw ConfigError(fmt::format("{}: sweep name pattern '{}' has a {{key}} that is not swept",
                                  origin, sweep.name_pattern));
  }
  return name;
}

// Every case crossed with every point of the sweep.
std::vector<StudyCase> cross(const std::vector<StudyCase>& cases, const Sweep& sweep,
                             bool implicit_case, const std::string& origin) {
  if (sweep.axes.empty()) return cases;
  std::vector<StudyCase> out;
  for (const StudyCase& c : cases) {
    std::vector<std::size_t> pick(sweep.axes.size(), 0);
    while (true) {
      StudyCase point = c;
      const std::string suffix = sweep_point_name(sweep, pick, origin);
      point.name = implicit_case ? suffix : c.name + "_" + suffix;
      for (std::size_t a = 0; a < sweep.axes.size(); ++a)
        point.overrides.push_back({sweep.axes[a].key, sweep.axes[a].values[pick[a]]});
      out.push_back(std::move(point));
      // Odometer: the last axis varies fastest.
      std::size_t a = sweep.axes.size();
      while (a > 0 && ++pick[a - 1] == sweep.axes[a - 1].values.size()) pick[--a] = 0;
      if (a == 0) break;
    }
  }
  return out;
}

std::vector<StudyCase> read_listed_cases(const toml::node& node,
                                         const std::vector<Override>& common,
                                         const std::string& origin) {
  const toml::array* list = node.as_array();
  if (!list || !list->is_array_of_tables())
    throw ConfigError(fmt::format("{}: 'case' must be [[case]] tables", where(origin, node)));
  std::vector<StudyCase> out;
  for (const toml::node& entry : *list) {
    const toml::table& t = *entry.as_table();
    const toml::node* name = t.get("name");
    if (!name)
      throw ConfigError(fmt::format("{}: each [[case]] needs a name", where(origin, entry)));
    StudyCase c{text_of(*name, "name", origin), common, {}};
    toml::table rest = t;
    rest.erase("name");
    flatten_overrides(rest, "", origin, c.overrides);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

Study load_study_text(const std::string& text, const std::string& origin, const fs::path& dir) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        fmt::format("{}:{}: not valid TOML: {}", origin, e.source().begin.line, e.description()));
  }
  Study study;
  study.name = fs::path(origin).stem().string();
  std::vector<Override> common;
  std::vector<StudyCase> paper_cases, listed;
  Sweep sweep;
  for (const auto& entry : root) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture
    // those in the lambdas below.
    const toml::key& k = entry.first;
    const toml::node& node = entry.second;
    const std::string key(k.str());
    auto table_of = [&]() -> const toml::table& {
      if (!node.is_table())
        throw ConfigError(
            fmt::format("{}: '{}' must be a table: [{}]", where(origin, node), key, key));
      return *node.as_table();
    };
    if (key == "name")
      study.name = text_of(node, key, origin);
    else if (key == "base")
      study.base_file = (dir / text_of(node, key, origin)).lexically_normal().string();
    else if (key == "paper")
      paper_cases = paper_study(parse_paper_scale(text_of(node, key, origin))).cases;
    else if (key == "set")
      flatten_overrides(table_of(), "", origin, common);
    else if (key == "sweep")
      sweep = read_sweep(table_of(), origin);
    else if (key == "seeds") {
      const std::optional<std::int64_t> n = node.value<std::int64_t>();
      if (!n || *n < 1 || *n > 1000)
        throw ConfigError(
            fmt::format("{}: 'seeds' must be a whole number from 1 to 1000", where(origin, node)));
      study.seeds = static_cast<int>(*n);
    } else if (key != "case") {
      throw ConfigError(
          fmt::format("{}: unknown study key '{}'; a study file has name, base, paper, seeds, "
                      "[set], [[case]] and [sweep]",
                      where(origin, node), key));
    }
  }
  for (const Override& o : common) {
    if (o.key == "name")
      throw ConfigError(fmt::format("{}: [set] cannot set 'name': each case has its own", origin));
  }
  // [set] goes on top of the paper's cases but under the user's own ones.
  for (StudyCase& c : paper_cases)
    c.overrides.insert(c.overrides.end(), common.begin(), common.end());
  if (const toml::node* cases = root.get("case"))
    listed = read_listed_cases(*cases, common, origin);

  std::vector<StudyCase> all = paper_cases;
  all.insert(all.end(), listed.begin(), listed.end());
  const bool implicit_case = all.empty();
  if (implicit_case) all.push_back({study.name, common, {}});
  study.cases = cross(all, sweep, implicit_case, origin);
  check_case_names(study);
  return study;
}

Study load_study_file(const fs::path& path) {
  std::string text;
  if (!read_whole_file(path, text)) {
    throw ConfigError(fmt::format("{}: cannot open the study file", path.string()));
  }
  return load_study_text(text, path.string(), path.parent_path());
}

}  // namespace finepack
