#include "study/study.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "config/config_error.hpp"
#include "config/param_table.hpp"

namespace finepack {
namespace {

bool folder_safe(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-' || ch == '+' ||
                    ch == '=';
    if (!ok) return false;
  }
  return true;
}

// A TOML string literal of `text` (basic string with the escapes TOML needs).
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::vector<Override> study_case_overrides(const StudyCase& c, const std::vector<Override>& extra) {
  std::vector<Override> all = c.overrides;
  all.insert(all.end(), extra.begin(), extra.end());
  // Last, so that summaries and plots always carry the folder's name.
  all.push_back({"name", toml_string(c.name)});
  return all;
}

CaseConfig resolve_study_case(const Study& study, const StudyCase& c,
                              const std::vector<Override>& extra) {
  try {
    return load_case(study.base_file, study_case_overrides(c, extra));
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("study '{}', case '{}': {}", study.name, c.name, e.what()));
  }
}

void check_case_names(const Study& study) {
  if (study.cases.empty()) throw ConfigError(fmt::format("study '{}' has no cases", study.name));
  std::set<std::string> seen;
  for (const StudyCase& c : study.cases) {
    if (!folder_safe(c.name)) {
      throw ConfigError(
          fmt::format("study '{}': case name '{}' cannot be a folder name; use letters, "
                      "digits and . _ - + = only",
                      study.name, c.name));
    }
    if (!seen.insert(c.name).second) {
      throw ConfigError(fmt::format(
          "study '{}': two cases are named '{}'; give them distinct names", study.name, c.name));
    }
  }
}

Study with_seeds(const Study& study, int seeds, const std::vector<Override>& extra) {
  if (seeds < 1) throw ConfigError(fmt::format("seeds must be at least 1, got {}", seeds));
  if (seeds == 1) {
    Study one = study;
    one.seeds = 1;
    return one;
  }
  for (const Override& o : extra) {
    if (o.key == "insertion.seed")
      throw ConfigError(
          "--set insertion.seed would give every seed of a case the same value; leave it out "
          "with seeds > 1 (each case's seeds start from its own insertion.seed)");
  }
  Study out = study;
  out.seeds = seeds;
  out.cases.clear();
  for (const StudyCase& c : study.cases) {
    const std::int64_t first = resolve_study_case(study, c, extra).insertion.seed;
    out.cases.push_back(c);
    for (int k = 1; k < seeds; ++k) {
      StudyCase s{fmt::format("{}.s{}", c.name, k + 1), c.overrides, group_of(c)};
      s.overrides.push_back({"insertion.seed", std::to_string(first + k)});
      out.cases.push_back(std::move(s));
    }
  }
  // Two runs of one configuration (a case's seed that another case already
  // has, as when the cases themselves differ only in their seed) would count
  // twice as independent.
  std::map<std::string, std::string> seen;
  for (const StudyCase& c : out.cases) {
    nlohmann::json j = config_to_json(resolve_study_case(out, c, extra));
    j.erase("name");
    const auto [it, fresh] = seen.emplace(j.dump(), c.name);
    if (!fresh) {
      throw ConfigError(fmt::format(
          "study '{}': with {} seeds, cases '{}' and '{}' are the same run; give the cases "
          "seeds further apart than {} or run them with seeds = 1",
          study.name, seeds, it->second, c.name, seeds));
    }
  }
  return out;
}

Study select_cases(const Study& study, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return study;
  Study out = study;
  out.cases.clear();
  for (const StudyCase& c : study.cases) {
    for (const std::string& p : patterns) {
      if (c.name.find(p) != std::string::npos) {
        out.cases.push_back(c);
        break;
      }
    }
  }
  for (const std::string& p : patterns) {
    bool hit = false;
    for (const StudyCase& c : study.cases) hit = hit || c.name.find(p) != std::string::npos;
    if (!hit)
      throw ConfigError(fmt::format("--only '{}' matches no case of study '{}'", p, study.name));
  }
  return out;
}

}  // namespace finepack
