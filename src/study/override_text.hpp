// Turning TOML values of a study file into override text (what `--set
// key=value` takes) and into short labels for case names.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "config/load_case.hpp"

namespace finepack {

// TOML text that parses back to the same value (floats exactly: shortest
// round-trip digits). ConfigError for dates, times and tables in arrays.
std::string override_text(const toml::node& value);

// A short, folder-safe label of a value for generated case names:
// 5e-05 -> "5e-05", [2, 8] -> "2-8", "auto" -> "auto".
std::string value_label(const toml::node& value);

// Every leaf of `table` as an override, sub-tables giving dotted keys; each
// key must be a config key (ConfigError naming origin:line and the nearest
// valid key otherwise).
void flatten_overrides(const toml::table& table, const std::string& prefix,
                       const std::string& origin, std::vector<Override>& out);

}  // namespace finepack
