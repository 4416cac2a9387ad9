// The [[events]] entries of a case file (docs/CONFIG.md, "Events"): at a
// time, set these keys. Read from TOML, written back as JSON (summary.json,
// checkpoints).
#pragma once

#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/case_config.hpp"

namespace finepack {

void read_events(const toml::node& node, const std::string& origin, CaseConfig& config);
[[nodiscard]] nlohmann::json events_to_json(const std::vector<EventEntry>& events);

}  // namespace finepack
