// Reads a case file (TOML) and command-line overrides into a CaseConfig,
// checking every key against the parameter table.
#pragma once

#include <string>
#include <vector>

#include "config/case_config.hpp"

namespace finepack {

// An override "dotted.key=value"; the value is read as TOML (a bare word that
// is not valid TOML is taken as a string).
struct Override {
  std::string key;
  std::string value;
  std::string origin = "--set";  // where it came from, for messages
};
Override parse_override(const std::string& assignment);

// path empty: the built-in default case (the paper's monosized 50 um).
// Throws ConfigError naming the file, line, key and what was expected.
CaseConfig load_case(const std::string& path, const std::vector<Override>& overrides = {});

// The config that config_to_json (param_table.hpp) wrote, read back through
// the same table (summary.json, checkpoints), with `overrides` on top.
CaseConfig config_from_json(const std::string& json_text, const std::string& origin,
                            const std::vector<Override>& overrides = {});

// The same from TOML text (tests, fuzzing); `origin` names it in messages.
CaseConfig load_case_text(const std::string& text, const std::string& origin,
                          const std::vector<Override>& overrides = {});

}  // namespace finepack
