// The [[walls]] entries of a case file (docs/CONFIG.md, "Walls"): read from
// TOML, checked, and written back as JSON (summary.json, checkpoints) in
// the keys they were read with.
#pragma once

#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/case_config.hpp"

namespace finepack {

void read_walls(const toml::node& node, const std::string& origin, CaseConfig& config);
[[nodiscard]] nlohmann::json walls_to_json(const std::vector<WallEntry>& walls);

}  // namespace finepack
