// One declaration per configuration key: name, unit, meaning, how to read it
// from TOML and how to show it. Config parsing, `finepack params` (the
// markdown of docs/CONFIG.md) and the resolved config in summary.json all
// come from this table, so they cannot drift apart.
#pragma once

#include <toml++/toml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "config/case_config.hpp"

namespace finepack {

struct ParamSpec {
  std::string key;   // dotted, e.g. "material.youngs_modulus"
  std::string unit;  // SI unit, "-" for dimensionless, "" for text
  std::string help;
  // Reads the TOML value into the config; throws ConfigError (without the
  // file name, which the caller adds) when the type or value is wrong.
  std::function<void(CaseConfig&, const toml::node&)> read;
  std::function<nlohmann::json(const CaseConfig&)> show;
};

const std::vector<ParamSpec>& param_table();

// The spec of a key, or nullptr.
const ParamSpec* find_param(std::string_view key);

// The valid key nearest to a misspelt one (edit distance), for suggestions.
std::string nearest_param(std::string_view key);

// All keys and their resolved values.
nlohmann::json config_to_json(const CaseConfig& config);

// The markdown table of every key (docs/CONFIG.md).
std::string params_markdown();

}  // namespace finepack
