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
#include "laws/part.hpp"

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

// The name among `names` nearest to a misspelt one (the first of equals).
std::string nearest_name(std::string_view key, const std::vector<std::string>& names);

// "file:line" of a node of the case file `origin` (the file alone where the
// node has no line: an override).
std::string where(const std::string& origin, const toml::node& n);

// The entries of `key` = [[key]] sections, or a message naming what each
// section is (`one`: "material", "pair", "wall").
const toml::array& array_of_tables(const toml::node& n, const std::string& origin,
                                   const std::string& key, const std::string& one);

// All keys and their resolved values.
nlohmann::json config_to_json(const CaseConfig& config);

// The markdown table of every key (docs/CONFIG.md).
std::string params_markdown();

// Every material constant any part reads, each once (the keys of a
// [[materials]] entry besides name, fraction and particles).
const std::vector<laws::MaterialKey>& all_material_keys();
// Reads a material constant from TOML, with its bound (throws ConfigError).
void read_material_key(const laws::MaterialKey& k, laws::Material& into, const toml::node& n);
// A number within a bound (throws ConfigError).
double read_number(const toml::node& n, laws::Bound bound);

}  // namespace finepack
